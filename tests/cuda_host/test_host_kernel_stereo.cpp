// The stereo kernels on the host executor: every ORB-SLAM3 stereo golden byte for byte, and
// randomized rectified pairs against the Reference backend.
#include <gtest/gtest.h>

#include "host_kernel_support.hpp"
#include "orbgpu/dump.hpp"
#include "orbgpu/extractor.hpp"
#include "orbgpu/stereo_dump.hpp"
#include "support/golden.hpp"
#include "support/stereo_checks.hpp"
#include "support/stereo_golden.hpp"
#include "support/synthetic_images.hpp"

namespace orbgpu::test {
namespace {

struct Case {
  size_t golden;
  KernelRun run;
};

std::vector<Case> cases() {
  std::vector<Case> out;
  for (size_t i = 0; i < stereo_goldens().size(); ++i) {
    out.push_back({i, kForward});
    if (i % 3 == 0) out.push_back({i, kReverse});
  }
  return out;
}

void PrintTo(const Case& c, std::ostream* os) { *os << stereo_goldens()[c.golden].name << " " << c.run.name; }

class HostKernelStereoGolden : public ::testing::TestWithParam<Case> {};

TEST_P(HostKernelStereoGolden, ByteIdentical) {
  const StereoGolden& g = stereo_goldens()[GetParam().golden];
  const cv::Mat l = load_stereo_image(g, false), r = load_stereo_image(g, true);
  if (l.empty() || r.empty()) GTEST_SKIP() << "images of " << g.name << " not found";
  cuda::HostKernelPipeline pipeline = make_pipeline(g.config, GetParam().run);
  const StereoFeatures s = pipeline.extract_stereo(l, r, g.calibration());
  EXPECT_EQ(first_difference(read_file(stereo_golden_path(g.dumps + ".L.tsv")), format_dump(s.left, l.size())), "");
  EXPECT_EQ(first_difference(read_file(stereo_golden_path(g.dumps + ".R.tsv")), format_dump(s.right, r.size())), "");
  EXPECT_EQ(first_difference(read_file(stereo_golden_path(g.name + ".tsv")),
                             format_stereo_dump(s, l.size(), g.calibration())),
            "");
}

INSTANTIATE_TEST_SUITE_P(AllGoldens, HostKernelStereoGolden, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<Case>& info) {
                           return stereo_goldens()[info.param.golden].name + "_" + info.param.run.name;
                         });

class HostKernelStereo : public ::testing::TestWithParam<KernelRun> {};

TEST_P(HostKernelStereo, RandomPairsEqualTheReference) {
  const cv::Size sizes[] = {{752, 480}, {1241, 376}, {512, 384}};
  int seed = 10;
  for (const cv::Size sz : sizes)
    for (int k = 0; k < 2; ++k, ++seed) {
      const auto [l, r] = shifted_pair(sz.width, sz.height, seed);
      ExtractorConfig c;
      c.nfeatures = 500 + 800 * k;
      c.scale_factor = k == 1 ? 1.3f : 1.2f;
      const StereoCalibration cal{300.0f + 50.0f * k, 30.0f + 7.0f * k};
      cuda::HostKernelPipeline pipeline = make_pipeline(c, GetParam());
      Extractor cpu(c, Backend::Reference);
      const StereoFeatures a = pipeline.extract_stereo(l, r, cal), b = cpu.extract_stereo(l, r, cal);
      const std::string what = std::to_string(sz.width) + "x" + std::to_string(sz.height) + " seed " + std::to_string(seed);
      ASSERT_EQ(format_dump(a.left, l.size()), format_dump(b.left, l.size())) << what;
      ASSERT_EQ(format_dump(a.right, r.size()), format_dump(b.right, r.size())) << what;
      expect_same_matches(b.matches, a.matches, what);
      int matched = 0;
      for (float u : a.matches.u_right) matched += u != -1.0f;
      EXPECT_GT(matched, 50) << what << ": the pair should match";
    }
}

TEST_P(HostKernelStereo, PairsWithoutCalibrationAndUnmatchablePairs) {
  const auto [l, r] = shifted_pair(752, 480, 3);
  const StereoCalibration c{435.2f, 47.872f};
  cuda::HostKernelPipeline pipeline = make_pipeline(ExtractorConfig{}, GetParam());
  Extractor cpu(ExtractorConfig{}, Backend::Reference);
  const StereoFeatures expected = cpu.extract_stereo(l, r, c);
  expect_same_matches(expected.matches, pipeline.extract_stereo(l, r, c).matches, "calibrated");
  const StereoFeatures plain = pipeline.extract_stereo(l, r, LappingArea{0, 0}, LappingArea{0, 0});
  EXPECT_TRUE(plain.matches.u_right.empty());
  EXPECT_EQ(format_dump(plain.left, l.size()), format_dump(expected.left, l.size()));
  expect_same_matches(expected.matches, pipeline.extract_stereo(l, r, c).matches, "calibrated again");
  const cv::Mat flat(480, 752, CV_8UC1, cv::Scalar(90));
  EXPECT_TRUE(pipeline.extract_stereo(flat, r, c).matches.u_right.empty());
  for (float u : pipeline.extract_stereo(l, flat, c).matches.u_right) EXPECT_EQ(u, -1.0f);
  EXPECT_THROW(pipeline.extract_stereo(l, r(cv::Rect(0, 0, 700, 480)), c), std::invalid_argument);
  EXPECT_THROW(pipeline.extract_stereo(l, r, StereoCalibration{-1.0f, 3.0f}), std::invalid_argument);
}

INSTANTIATE_TEST_SUITE_P(Runs, HostKernelStereo, ::testing::Values(kForward, kReverse),
                         [](const ::testing::TestParamInfo<KernelRun>& info) { return info.param.name; });

}  // namespace
}  // namespace orbgpu::test
