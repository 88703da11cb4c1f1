// ORB_SLAM3::ComputeStereoMatches called the way ORB-SLAM3's stereo Frame calls its own: every
// golden of the real matcher, byte for byte, on every adapter backend.
#include <gtest/gtest.h>

#include <tuple>

#include "adapter_support.hpp"
#include "frame_like.h"
#include "orbgpu/stereo_dump.hpp"
#include "support/golden.hpp"
#include "support/stereo_golden.hpp"

namespace orbgpu::test {
namespace {

using ORB_SLAM3::ORBextractorBackend;
using orbgpu_adapter_test::FrameLike;

class AdapterStereoMatches
    : public ::testing::TestWithParam<std::tuple<size_t, ORBextractorBackend>> {};

TEST_P(AdapterStereoMatches, FrameFillsMvuRightAndMvDepthLikeOrbSlam3) {
  const StereoGolden& g = stereo_goldens()[std::get<0>(GetParam())];
  const ORBextractorBackend backend = std::get<1>(GetParam());
  if (cuda_missing(backend)) GTEST_SKIP() << kNoCuda;
  const cv::Mat left = load_stereo_image(g, false), right = load_stereo_image(g, true);
  ASSERT_FALSE(left.empty() || right.empty()) << "images of " << g.name << " not found";
  ORB_SLAM3::ORBextractor el = make_adapter(g.config, backend), er = make_adapter(g.config, backend);
  const StereoCalibration c = g.calibration();
  const FrameLike frame(left, right, &el, &er, c.bf, c.fx);

  StereoFeatures s;
  s.left.keypoints = frame.mvKeys;
  s.right.keypoints = frame.mvKeysRight;
  s.matches.u_right = frame.mvuRight;
  s.matches.depth = frame.mvDepth;
  EXPECT_EQ(first_difference(read_file(stereo_golden_path(g.name + ".tsv")),
                             format_stereo_dump(s, left.size(), c)), "");
}

INSTANTIATE_TEST_SUITE_P(
    AllGoldens, AdapterStereoMatches,
    ::testing::Combine(::testing::Range<size_t>(0, 12),
                       ::testing::Values(ORBextractorBackend::Reference, ORBextractorBackend::Portable,
                                         ORBextractorBackend::Cuda)),
    [](const auto& info) {
      return stereo_goldens()[std::get<0>(info.param)].name + "_" + backend_name(std::get<1>(info.param));
    });

TEST(AdapterStereoMatches, BadInputIsAClearError) {
  const StereoGolden& g = stereo_goldens()[3];
  const cv::Mat left = load_stereo_image(g, false), right = load_stereo_image(g, true);
  ASSERT_FALSE(left.empty() || right.empty());
  ORB_SLAM3::ORBextractor el = make_adapter(g.config, ORBextractorBackend::Reference);
  ORB_SLAM3::ORBextractor er = make_adapter(g.config, ORBextractorBackend::Reference);
  FrameLike frame(left, right, &el, &er);
  std::vector<float> u, d;
  EXPECT_THROW(ORB_SLAM3::ComputeStereoMatches(nullptr, &er, frame.mvKeys, frame.mDescriptors, frame.mvKeysRight,
                                               frame.mDescriptorsRight, 47.872f, 435.2f, u, d),
               std::invalid_argument);
  EXPECT_THROW(ORB_SLAM3::ComputeStereoMatches(&el, &er, frame.mvKeys, frame.mDescriptors, frame.mvKeysRight,
                                               frame.mDescriptorsRight, 0.0f, 435.2f, u, d),
               std::invalid_argument);
  // The right extractor last saw an image of another size.
  const cv::Mat small = right(cv::Rect(0, 0, 640, 480)).clone();
  std::vector<int> lapping = {0, 0};
  std::vector<cv::KeyPoint> kps;
  cv::Mat desc;
  er(small, cv::Mat(), kps, desc, lapping);
  EXPECT_THROW(ORB_SLAM3::ComputeStereoMatches(&el, &er, frame.mvKeys, frame.mDescriptors, kps, desc, 47.872f,
                                               435.2f, u, d),
               std::invalid_argument);
}

}  // namespace
}  // namespace orbgpu::test
