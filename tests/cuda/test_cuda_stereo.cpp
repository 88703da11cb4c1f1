// The Cuda backend's stereo matching: every ORB-SLAM3 golden byte for byte, the matching kernels
// against their host twin (the Portable matcher) on the same device features and pyramids, and
// randomized rectified pairs against the Reference backend.
#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "cuda_test_support.hpp"
#include "orbgpu/cuda_extractor.hpp"
#include "orbgpu/stereo_dump.hpp"
#include "support/golden.hpp"
#include "support/stereo_checks.hpp"
#include "support/stereo_golden.hpp"

namespace orbgpu::test {
namespace {

class CudaStereoGolden : public ::testing::TestWithParam<size_t> {};

TEST_P(CudaStereoGolden, ByteIdentical) {
  ORBGPU_REQUIRE_GPU();
  const StereoGolden& g = stereo_goldens()[GetParam()];
  const cv::Mat l = load_stereo_image(g, false), r = load_stereo_image(g, true);
  ASSERT_FALSE(l.empty() || r.empty()) << "images of " << g.name << " not found";
  Extractor ex(g.config, Backend::Cuda);
  const StereoFeatures s = ex.extract_stereo(l, r, g.calibration());
  EXPECT_EQ(first_difference(read_file(stereo_golden_path(g.dumps + ".L.tsv")), format_dump(s.left, l.size())), "");
  EXPECT_EQ(first_difference(read_file(stereo_golden_path(g.dumps + ".R.tsv")), format_dump(s.right, r.size())), "");
  EXPECT_EQ(first_difference(read_file(stereo_golden_path(g.name + ".tsv")),
                             format_stereo_dump(s, l.size(), g.calibration())), "");
}

INSTANTIATE_TEST_SUITE_P(AllGoldens, CudaStereoGolden, ::testing::Range<size_t>(0, 12),
                         [](const auto& info) { return stereo_goldens()[info.param].name; });

// Stage check: the kernels' matches equal the host twin run on the device's own features and
// pyramids, so a mismatch here is the matching kernels', not the extraction's.
TEST(CudaStereoStages, KernelsEqualTheirHostTwin) {
  ORBGPU_REQUIRE_GPU();
  for (int seed = 0; seed < 6; ++seed) {
    const auto [l, r] = shifted_pair(752, 480, seed);
    CudaExtractor gpu(ExtractorConfig{});
    const StereoCalibration c{435.2f, 47.872f};
    const StereoFeatures s = gpu.extract_stereo(l, r, c);
    const StereoMatches twin = match_stereo(s.left, s.right, gpu.pyramid(0), gpu.pyramid(1), gpu.scales(), c,
                                            StereoMatcher::Portable);
    expect_same_matches(twin, s.matches, "seed " + std::to_string(seed));
    int matched = 0;
    for (float u : s.matches.u_right) matched += u != -1.0f;
    EXPECT_GT(matched, 50) << "seed " << seed << ": the pair should match";
  }
}

TEST(CudaStereoRandom, PairsEqualTheReference) {
  ORBGPU_REQUIRE_GPU();
  const cv::Size sizes[] = {{752, 480}, {640, 480}, {1241, 376}, {512, 384}, {1280, 720}};
  int seed = 10;
  for (const cv::Size sz : sizes)
    for (int k = 0; k < 4; ++k, ++seed) {
      const auto [l, r] = shifted_pair(sz.width, sz.height, seed);
      ExtractorConfig c;
      c.nfeatures = 500 + 400 * k;
      c.scale_factor = k == 3 ? 1.3f : 1.2f;
      const StereoCalibration cal{300.0f + 50.0f * k, 30.0f + 7.0f * k};
      Extractor gpu(c, Backend::Cuda), cpu(c, Backend::Reference);
      const StereoFeatures a = gpu.extract_stereo(l, r, cal), b = cpu.extract_stereo(l, r, cal);
      const std::string what = std::to_string(sz.width) + "x" + std::to_string(sz.height) + " seed " + std::to_string(seed);
      ASSERT_EQ(format_dump(a.left, l.size()), format_dump(b.left, l.size())) << what;
      ASSERT_EQ(format_dump(a.right, r.size()), format_dump(b.right, r.size())) << what;
      expect_same_matches(b.matches, a.matches, what);
    }
}

TEST(CudaStereoApi, AsyncSubmitCollectAndMixedCalls) {
  ORBGPU_REQUIRE_GPU();
  const auto [l, r] = shifted_pair(752, 480, 3);
  const StereoCalibration c{435.2f, 47.872f};
  Extractor cpu(ExtractorConfig{}, Backend::Reference);
  const StereoFeatures expected = cpu.extract_stereo(l, r, c);
  CudaExtractor gpu(ExtractorConfig{});
  for (int round = 0; round < 3; ++round) {
    gpu.submit_stereo(l, r, c);
    const StereoFeatures got = gpu.collect_stereo();
    expect_same_matches(expected.matches, got.matches, "round " + std::to_string(round));
    // A pair without a calibration in between returns no matches and leaves the next intact.
    const StereoFeatures plain = gpu.extract_stereo(l, r, LappingArea{0, 0}, LappingArea{0, 0});
    EXPECT_TRUE(plain.matches.u_right.empty());
    EXPECT_EQ(format_dump(plain.left, l.size()), format_dump(expected.left, l.size()));
  }
  EXPECT_THROW(gpu.extract_stereo(l, r(cv::Rect(0, 0, 700, 480)), c), std::invalid_argument);
  EXPECT_THROW(gpu.extract_stereo(l, r, StereoCalibration{-1.0f, 3.0f}), std::invalid_argument);
  const cv::Mat flat(480, 752, CV_8UC1, cv::Scalar(90));
  EXPECT_TRUE(gpu.extract_stereo(flat, r, c).matches.u_right.empty());
  const StereoFeatures none = gpu.extract_stereo(l, flat, c);
  for (float u : none.matches.u_right) EXPECT_EQ(u, -1.0f);
}

}  // namespace
}  // namespace orbgpu::test
