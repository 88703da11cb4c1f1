// The kernels on the host executor against every golden dump of the real ORB-SLAM3 extractor
// (forward order) and a share of them in the other kernel variants, byte for byte.
#include <gtest/gtest.h>

#include "host_kernel_support.hpp"
#include "orbgpu/dump.hpp"
#include "support/golden.hpp"
#include "support/imgcodecs_decoder.hpp"
#include "support/test_images.hpp"

namespace orbgpu::test {
namespace {

struct Case {
  std::string folder, name;
  KernelRun run;
};

std::vector<Case> cases() {
  std::vector<Case> out;
  for (const GoldenSet& s : golden_sets()) {
    const std::vector<std::string> names = golden_names(s.folder);
    for (size_t i = 0; i < names.size(); ++i) {
      out.push_back({s.folder, names[i], kForward});
      if (i % 6 == 0) out.push_back({s.folder, names[i], kReverse});
      if (i % 12 == 3) out.push_back({s.folder, names[i], kSequentialOctree});
    }
  }
  return out;
}

void PrintTo(const Case& c, std::ostream* os) { *os << c.folder << "/" << c.name << " " << c.run.name; }

class HostKernelGolden : public ::testing::TestWithParam<Case> {};

TEST_P(HostKernelGolden, ByteIdenticalToTheGolden) {
  const Case& c = GetParam();
  const cv::Mat img = load_image(c.name);
  if (img.empty()) GTEST_SKIP() << "image " << c.name << " not in " << image_dir();
  const GoldenSet& set = golden_set(c.folder);
  cuda::HostKernelPipeline pipeline = make_pipeline(set.config, c.run);
  const std::string actual = format_dump(pipeline.extract(img, set.lapping), img.size());
  EXPECT_EQ(first_difference(read_file(golden_path(c.folder, c.name)), actual), "");
}

INSTANTIATE_TEST_SUITE_P(All, HostKernelGolden, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<Case>& info) {
                           std::string n = info.param.folder + "_" + info.param.name + "_" + info.param.run.name;
                           for (char& ch : n)
                             if (!isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return n;
                         });

}  // namespace
}  // namespace orbgpu::test
