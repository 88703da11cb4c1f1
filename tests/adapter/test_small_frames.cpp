// Frames smaller than 67x67: ORB-SLAM3 accepts them and finds no keypoints, so the adapter
// returns an empty result instead of throwing (adapters/orbslam3/README.md), and the next
// normal frame is unaffected.
#include <gtest/gtest.h>

#include "adapter_support.hpp"
#include "support/golden.hpp"
#include "support/test_images.hpp"

namespace orbgpu::test {
namespace {

using ORB_SLAM3::ORBextractorBackend;

cv::Mat textured(int width, int height) {
  cv::Mat image(height, width, CV_8UC1);
  cv::RNG rng(11);
  rng.fill(image, cv::RNG::UNIFORM, 0, 256);
  return image;
}

class AdapterSmallFrames : public ::testing::TestWithParam<ORBextractorBackend> {};

TEST_P(AdapterSmallFrames, ReturnEmptyInsteadOfThrowing) {
  if (cuda_missing(GetParam())) GTEST_SKIP() << kNoCuda;
  const ExtractorConfig config = golden_set("default").config;
  ORB_SLAM3::ORBextractor adapter = make_adapter(config, GetParam());
  std::vector<int> lapping = {0, 1000};
  const std::vector<int> lapping_before = lapping;
  for (const cv::Size size : {cv::Size(1, 1), cv::Size(66, 66), cv::Size(66, 480),
                              cv::Size(640, 66), cv::Size(40, 40), cv::Size(35, 500)}) {
    SCOPED_TRACE(size);
    // Outputs of an earlier frame, which must not survive.
    std::vector<cv::KeyPoint> keypoints(5, cv::KeyPoint(10.f, 10.f, 31.f));
    cv::Mat descriptors(5, 32, CV_8UC1, cv::Scalar(7));
    int mono = -2;
    ASSERT_NO_THROW(mono = adapter(textured(size.width, size.height), cv::Mat(), keypoints,
                                   descriptors, lapping));
    EXPECT_EQ(mono, 0);
    EXPECT_TRUE(keypoints.empty());
    EXPECT_TRUE(descriptors.empty());
    EXPECT_EQ(descriptors.data, nullptr);
    ASSERT_EQ(adapter.mvImagePyramid.size(), static_cast<size_t>(config.nlevels));
    for (const cv::Mat& level : adapter.mvImagePyramid) EXPECT_TRUE(level.empty());
    EXPECT_EQ(lapping, lapping_before);
  }
}

TEST_P(AdapterSmallFrames, TheNextNormalFrameIsUnaffected) {
  if (cuda_missing(GetParam())) GTEST_SKIP() << kNoCuda;
  const ExtractorConfig config = golden_set("default").config;
  ORB_SLAM3::ORBextractor fresh = make_adapter(config, GetParam());
  ORB_SLAM3::ORBextractor used = make_adapter(config, GetParam());
  std::vector<int> lapping = {0, 1000};
  for (const cv::Size size : {cv::Size(67, 67), cv::Size(320, 240)}) {
    SCOPED_TRACE(size);
    const cv::Mat frame = textured(size.width, size.height);
    std::vector<cv::KeyPoint> keypoints_fresh, keypoints_used;
    cv::Mat descriptors_fresh, descriptors_used;
    const int mono_fresh = fresh(frame, cv::Mat(), keypoints_fresh, descriptors_fresh, lapping);
    used(textured(20, 20), cv::Mat(), keypoints_used, descriptors_used, lapping);
    const int mono_used = used(frame, cv::Mat(), keypoints_used, descriptors_used, lapping);
    ASSERT_FALSE(keypoints_fresh.empty());
    EXPECT_EQ(adapter_dump(keypoints_used, descriptors_used, mono_used, size),
              adapter_dump(keypoints_fresh, descriptors_fresh, mono_fresh, size));
    ASSERT_EQ(used.mvImagePyramid.size(), fresh.mvImagePyramid.size());
    for (size_t l = 0; l < fresh.mvImagePyramid.size(); ++l) {
      ASSERT_EQ(used.mvImagePyramid[l].size(), fresh.mvImagePyramid[l].size()) << l;
      EXPECT_EQ(cv::norm(used.mvImagePyramid[l], fresh.mvImagePyramid[l], cv::NORM_INF), 0.0) << l;
    }
  }
}

TEST_P(AdapterSmallFrames, WrongTypesStillThrowAtAnySize) {
  if (cuda_missing(GetParam())) GTEST_SKIP() << kNoCuda;
  ORB_SLAM3::ORBextractor adapter = make_adapter(golden_set("default").config, GetParam());
  std::vector<cv::KeyPoint> keypoints;
  cv::Mat descriptors;
  std::vector<int> lapping = {0, 1000};
  const cv::Mat small_color(40, 40, CV_8UC3, cv::Scalar::all(0));
  EXPECT_THROW(adapter(small_color, cv::Mat(), keypoints, descriptors, lapping),
               std::invalid_argument);
  const cv::Mat small_float(40, 40, CV_32FC1, cv::Scalar(0));
  EXPECT_THROW(adapter(small_float, cv::Mat(), keypoints, descriptors, lapping),
               std::invalid_argument);
}

INSTANTIATE_TEST_SUITE_P(Backends, AdapterSmallFrames,
                         ::testing::Values(ORBextractorBackend::Reference,
                                           ORBextractorBackend::Portable, ORBextractorBackend::Cuda),
                         [](const ::testing::TestParamInfo<ORBextractorBackend>& info) {
                           return backend_name(info.param);
                         });

}  // namespace
}  // namespace orbgpu::test
