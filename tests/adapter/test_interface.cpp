// ORB-SLAM3's ORBextractor contract beyond the golden outputs: getters, empty input, the ignored
// mask, output buffers.
#include <gtest/gtest.h>

#include "adapter_support.hpp"
#include "support/golden.hpp"
#include "support/test_images.hpp"

namespace orbgpu::test {
namespace {

using ORB_SLAM3::ORBextractorBackend;

class AdapterGetters : public ::testing::TestWithParam<std::string> {};

TEST_P(AdapterGetters, EqualScaleTables) {
  const ExtractorConfig config = golden_set(GetParam()).config;
  ORB_SLAM3::ORBextractor adapter = make_adapter(config, ORBextractorBackend::Reference);
  const ScaleTables tables = ScaleTables::compute(config);
  EXPECT_EQ(adapter.GetLevels(), config.nlevels);
  EXPECT_EQ(adapter.GetScaleFactor(), config.scale_factor);
  EXPECT_EQ(adapter.GetScaleFactors(), tables.scale_factors);
  EXPECT_EQ(adapter.GetInverseScaleFactors(), tables.inv_scale_factors);
  EXPECT_EQ(adapter.GetScaleSigmaSquares(), tables.sigma2);
  EXPECT_EQ(adapter.GetInverseScaleSigmaSquares(), tables.inv_sigma2);
  // As ORB-SLAM3's constructor: one (still empty) entry per level before the first call.
  ASSERT_EQ(adapter.mvImagePyramid.size(), static_cast<size_t>(config.nlevels));
  for (const cv::Mat& level : adapter.mvImagePyramid) EXPECT_TRUE(level.empty());
}

INSTANTIATE_TEST_SUITE_P(Sets, AdapterGetters, ::testing::Values("default", "kitti", "variant"));

TEST(AdapterCall, EmptyImageReturnsMinusOneAndLeavesOutputsUntouched) {
  const cv::Mat img = load_image("aloeL");
  ASSERT_FALSE(img.empty()) << "sample image not found in " << image_dir();
  ORB_SLAM3::ORBextractor adapter =
      make_adapter(golden_set("default").config, ORBextractorBackend::Reference);
  std::vector<cv::KeyPoint> keypoints;
  cv::Mat descriptors;
  std::vector<int> lapping = {0, 1000};
  adapter(img, cv::Mat(), keypoints, descriptors, lapping);
  ASSERT_FALSE(keypoints.empty());
  const std::vector<cv::KeyPoint> keypoints_before = keypoints;
  const cv::Mat descriptors_before = descriptors.clone();
  const uchar* descriptor_data = descriptors.data;
  const uchar* level0_data = adapter.mvImagePyramid[0].data;

  EXPECT_EQ(adapter(cv::Mat(), cv::Mat(), keypoints, descriptors, lapping), -1);
  ASSERT_EQ(keypoints.size(), keypoints_before.size());
  for (size_t i = 0; i < keypoints.size(); ++i) {
    EXPECT_EQ(keypoints[i].pt, keypoints_before[i].pt);
    EXPECT_EQ(keypoints[i].octave, keypoints_before[i].octave);
  }
  EXPECT_EQ(descriptors.data, descriptor_data);
  EXPECT_EQ(cv::norm(descriptors, descriptors_before, cv::NORM_INF), 0.0);
  EXPECT_EQ(adapter.mvImagePyramid[0].data, level0_data);
  EXPECT_EQ(lapping, (std::vector<int>{0, 1000}));
}

TEST(AdapterCall, MaskIsIgnored) {
  const cv::Mat img = load_image("left01");
  ASSERT_FALSE(img.empty()) << "sample image not found in " << image_dir();
  ORB_SLAM3::ORBextractor adapter =
      make_adapter(golden_set("stereo").config, ORBextractorBackend::Reference);
  const cv::Mat mask = cv::Mat::zeros(img.size(), CV_8UC1);
  std::vector<cv::KeyPoint> keypoints;
  cv::Mat descriptors;
  std::vector<int> lapping = {0, 0};
  const int mono = adapter(img, mask, keypoints, descriptors, lapping);
  EXPECT_EQ(first_difference(read_file(golden_path("stereo", "left01")),
                             adapter_dump(keypoints, descriptors, mono, img.size())),
            "");
}

TEST(AdapterCall, DescriptorsAreWrittenIntoTheCallersBuffer) {
  const cv::Mat img = load_image("aloeL");
  ASSERT_FALSE(img.empty()) << "sample image not found in " << image_dir();
  ORB_SLAM3::ORBextractor adapter =
      make_adapter(golden_set("stereo").config, ORBextractorBackend::Reference);
  std::vector<cv::KeyPoint> keypoints;
  cv::Mat descriptors;
  std::vector<int> lapping = {0, 0};
  adapter(img, cv::Mat(), keypoints, descriptors, lapping);
  const uchar* first = descriptors.data;
  adapter(img, cv::Mat(), keypoints, descriptors, lapping);
  EXPECT_EQ(descriptors.data, first);  // same size and type: create() keeps the buffer
  EXPECT_EQ(descriptors.type(), CV_8UC1);
  EXPECT_EQ(descriptors.cols, 32);
}

TEST(AdapterCall, NoKeypointsClearsKeypointsAndReleasesDescriptors) {
  const cv::Mat flat(240, 320, CV_8UC1, cv::Scalar(128));
  ORB_SLAM3::ORBextractor adapter =
      make_adapter(golden_set("default").config, ORBextractorBackend::Reference);
  std::vector<cv::KeyPoint> keypoints(3);
  cv::Mat descriptors(3, 32, CV_8UC1, cv::Scalar(7));
  std::vector<int> lapping = {0, 1000};
  EXPECT_EQ(adapter(flat, cv::Mat(), keypoints, descriptors, lapping), 0);
  EXPECT_TRUE(keypoints.empty());
  EXPECT_TRUE(descriptors.empty());
  EXPECT_EQ(descriptors.data, nullptr);
}

TEST(AdapterCall, BadInputsThrow) {
  ORB_SLAM3::ORBextractor adapter =
      make_adapter(golden_set("default").config, ORBextractorBackend::Reference);
  std::vector<cv::KeyPoint> keypoints;
  cv::Mat descriptors;
  std::vector<int> lapping = {0, 1000};
  const cv::Mat color(240, 320, CV_8UC3, cv::Scalar::all(0));
  EXPECT_THROW(adapter(color, cv::Mat(), keypoints, descriptors, lapping), std::invalid_argument);
  std::vector<int> short_lapping = {0};
  const cv::Mat gray(240, 320, CV_8UC1, cv::Scalar(0));
  EXPECT_THROW(adapter(gray, cv::Mat(), keypoints, descriptors, short_lapping),
               std::invalid_argument);
  EXPECT_THROW(ORB_SLAM3::ORBextractor(1000, 1.2f, 0, 20, 7, ORBextractorBackend::Reference),
               std::invalid_argument);
}

}  // namespace
}  // namespace orbgpu::test
