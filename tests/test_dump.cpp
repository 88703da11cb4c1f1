#include <sstream>

#include <gtest/gtest.h>

#include "orbgpu/dump.hpp"
#include "support/golden.hpp"

namespace orbgpu::test {
namespace {

TEST(Dump, RoundTripsEveryGoldenFileOfAFolder) {
  for (const std::string& name : golden_names("variant")) {
    const std::string text = read_file(golden_path("variant", name));
    std::istringstream in(text);
    const Dump d = parse_dump(in, name);
    EXPECT_EQ(format_dump(d.features, d.image_size), text) << name;
  }
}

TEST(Dump, RejectsMalformedInput) {
  std::istringstream bad_header("# n=x\n");
  EXPECT_THROW(parse_dump(bad_header, "h"), std::runtime_error);
  std::istringstream truncated("# n=2 monoIndex=0 w=10 h=10\n0\t1\t2\t31\t0\t20\t0\t" +
                               std::string(64, 'a') + "\n");
  EXPECT_THROW(parse_dump(truncated, "t"), std::runtime_error);
  std::istringstream bad_hex("# n=1 monoIndex=0 w=10 h=10\n0\t1\t2\t31\t0\t20\t0\t" +
                             std::string(63, 'a') + "z\n");
  EXPECT_THROW(parse_dump(bad_hex, "x"), std::runtime_error);
  EXPECT_THROW(read_dump("/nonexistent/file.tsv"), std::runtime_error);
}

}  // namespace
}  // namespace orbgpu::test
