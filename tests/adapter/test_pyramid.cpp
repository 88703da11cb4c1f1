// mvImagePyramid as ORB-SLAM3 leaves it: orbgpu's level images, as interior views of buffers
// padded by 19 pixels of reflect-101 (the stereo matcher reads windows around keypoints).
#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include "adapter_support.hpp"
#include "support/golden.hpp"
#include "support/test_images.hpp"

namespace orbgpu::test {
namespace {

using ORB_SLAM3::ORBextractorBackend;

constexpr int kPad = 19;

int extract(ORB_SLAM3::ORBextractor& extractor, const cv::Mat& image) {
  std::vector<cv::KeyPoint> keypoints;
  cv::Mat descriptors;
  std::vector<int> lapping = {0, 1000};
  return extractor(image, cv::noArray(), keypoints, descriptors, lapping);
}

// The padded buffer around an interior view.
cv::Mat padded(const cv::Mat& level) {
  cv::Size whole;
  cv::Point offset;
  level.locateROI(whole, offset);
  EXPECT_EQ(offset, cv::Point(kPad, kPad));
  EXPECT_EQ(whole, level.size() + cv::Size(2 * kPad, 2 * kPad));
  cv::Mat out = level;
  return out.adjustROI(kPad, kPad, kPad, kPad);
}

bool same(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() && cv::norm(a, b, cv::NORM_INF) == 0;
}

class AdapterPyramid : public ::testing::TestWithParam<std::string> {};

TEST_P(AdapterPyramid, LevelsEqualOrbgpuAndPaddingIsReflect101) {
  const cv::Mat img = load_image(GetParam());
  ASSERT_FALSE(img.empty()) << "sample image not found in " << image_dir();
  const ExtractorConfig config = golden_set("default").config;
  ORB_SLAM3::ORBextractor adapter = make_adapter(config, ORBextractorBackend::Reference);
  Extractor reference(config, Backend::Reference);
  extract(adapter, img);
  reference.extract(img, LappingArea::monocular());
  const std::vector<cv::Mat> expected = reference.pyramid();

  ASSERT_EQ(adapter.mvImagePyramid.size(), static_cast<size_t>(config.nlevels));
  for (int l = 0; l < config.nlevels; ++l) {
    SCOPED_TRACE("level " + std::to_string(l));
    const cv::Mat& level = adapter.mvImagePyramid[l];
    EXPECT_EQ(level.size(), ScaleTables::compute(config).level_size(img.size(), l));
    EXPECT_TRUE(same(level, expected[l]));

    const cv::Mat frame = padded(level);
    cv::Mat reflected;
    cv::copyMakeBorder(level, reflected, kPad, kPad, kPad, kPad, cv::BORDER_REFLECT_101);
    EXPECT_TRUE(same(frame, reflected));
    // By hand: index -k maps to k, index n-1+k to n-1-k.
    const int w = level.cols, h = level.rows;
    EXPECT_EQ(frame.at<uchar>(kPad - 3, kPad), level.at<uchar>(3, 0));
    EXPECT_EQ(frame.at<uchar>(kPad, kPad - 5), level.at<uchar>(0, 5));
    EXPECT_EQ(frame.at<uchar>(kPad + h - 1 + 7, kPad + w - 1), level.at<uchar>(h - 1 - 7, w - 1));
    EXPECT_EQ(frame.at<uchar>(0, 0), level.at<uchar>(kPad, kPad));
    EXPECT_EQ(frame.at<uchar>(frame.rows - 1, frame.cols - 1),
              level.at<uchar>(h - 1 - kPad, w - 1 - kPad));
  }
}

INSTANTIATE_TEST_SUITE_P(Images, AdapterPyramid,
                         ::testing::Values("aloeL", "left01", "graf1", "box_in_scene"),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           return test_name(info.param);
                         });

TEST(AdapterPyramid, RefreshedByEachCall) {
  const cv::Mat first = load_image("aloeL"), second = load_image("left01");
  ASSERT_FALSE(first.empty() || second.empty()) << "sample images not found in " << image_dir();
  ORB_SLAM3::ORBextractor adapter =
      make_adapter(golden_set("default").config, ORBextractorBackend::Reference);
  extract(adapter, first);
  extract(adapter, second);
  EXPECT_TRUE(same(adapter.mvImagePyramid[0], second));
}

// ORB-SLAM3 pads level 0 with the parent image's real pixels when the input is a sub-view.
TEST(AdapterPyramid, Level0OfARegionIsFramedByTheParentImage) {
  const cv::Mat parent = load_image("graf1");
  ASSERT_FALSE(parent.empty()) << "sample image not found in " << image_dir();
  const cv::Rect inner(40, 30, parent.cols - 80, parent.rows - 60);
  ORB_SLAM3::ORBextractor adapter =
      make_adapter(golden_set("default").config, ORBextractorBackend::Reference);
  extract(adapter, parent(inner));
  const cv::Rect framed(inner.x - kPad, inner.y - kPad, inner.width + 2 * kPad,
                        inner.height + 2 * kPad);
  EXPECT_TRUE(same(padded(adapter.mvImagePyramid[0]), parent(framed)));
}

}  // namespace
}  // namespace orbgpu::test
