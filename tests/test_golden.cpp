// Every golden dump of the real ORB-SLAM3 extractor, reproduced byte for byte.
#include <gtest/gtest.h>

#include "orbgpu/dump.hpp"
#include "orbgpu/extractor.hpp"
#include "support/golden.hpp"
#include "support/imgcodecs_decoder.hpp"
#include "support/test_images.hpp"

namespace orbgpu::test {
namespace {

struct GoldenCase {
  Backend backend;
  std::string folder, name;
};

std::vector<GoldenCase> all_cases() {
  std::vector<GoldenCase> cases;
  for (Backend b : {Backend::Reference, Backend::Portable})
    for (const GoldenSet& s : golden_sets())
      for (const std::string& n : golden_names(s.folder)) cases.push_back({b, s.folder, n});
  return cases;
}

void PrintTo(const GoldenCase& c, std::ostream* os) {
  *os << to_string(c.backend) << " " << c.folder << "/" << c.name;
}

class GoldenDump : public ::testing::TestWithParam<GoldenCase> {};

TEST_P(GoldenDump, ByteIdentical) {
  const GoldenCase& c = GetParam();
  const cv::Mat img = load_image(c.name);
  ASSERT_FALSE(img.empty()) << "sample image " << c.name << " not found in " << image_dir()
                            << " (install opencv-doc)";
  const GoldenSet& set = golden_set(c.folder);
  Extractor ex(set.config, c.backend);
  const Features f = ex.extract(img, set.lapping);
  const std::string expected = read_file(golden_path(c.folder, c.name));
  const std::string actual = format_dump(f, img.size());
  EXPECT_EQ(first_difference(expected, actual), "");
}

TEST(GoldenDumps, AllSetsPresent) {
  EXPECT_EQ(golden_names("default").size(), 90u);
  EXPECT_EQ(golden_names("stereo").size(), 90u);
  EXPECT_EQ(golden_names("kitti").size(), 23u);
  EXPECT_EQ(golden_names("variant").size(), 23u);
}

INSTANTIATE_TEST_SUITE_P(All, GoldenDump, ::testing::ValuesIn(all_cases()),
                         [](const ::testing::TestParamInfo<GoldenCase>& info) {
                           std::string n = to_string(info.param.backend) + "_" +
                                           info.param.folder + "_" + info.param.name;
                           for (char& ch : n)
                             if (!isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return n;
                         });

}  // namespace
}  // namespace orbgpu::test
