// Bad images and configs give clear exceptions; odd but valid inputs give defined results.
#include <functional>
#include <limits>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "orbgpu/dump.hpp"
#include "orbgpu/extractor.hpp"
#include "support/imgcodecs_decoder.hpp"
#include "support/test_images.hpp"

namespace orbgpu {
namespace {

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "<no std::invalid_argument thrown>";
}

cv::Mat noise(int w, int h, int seed = 1) {
  cv::Mat m(h, w, CV_8UC1);
  cv::RNG rng(seed);
  rng.fill(m, cv::RNG::UNIFORM, 0, 256);
  cv::Mat blurred;
  cv::GaussianBlur(m, blurred, cv::Size(3, 3), 0.8);  // corners, not single-pixel salt
  return blurred;
}

class BadInput : public ::testing::TestWithParam<Backend> {};

TEST_P(BadInput, RejectsEmptyImage) {
  Extractor ex({}, GetParam());
  EXPECT_NE(message_of([&] { ex.extract(cv::Mat()); }).find("empty"), std::string::npos);
}

TEST_P(BadInput, RejectsWrongTypes) {
  Extractor ex({}, GetParam());
  for (int type : {CV_8UC3, CV_16UC1, CV_32FC1, CV_8SC1}) {
    const cv::Mat img(100, 100, type, cv::Scalar::all(0));
    EXPECT_NE(message_of([&] { ex.extract(img); }).find("CV_8UC1"), std::string::npos)
        << cv::typeToString(type);
  }
}

TEST_P(BadInput, RejectsImagesTooSmallForTheBorder) {
  Extractor ex({}, GetParam());
  for (cv::Size s : {cv::Size(1, 1), cv::Size(66, 200), cv::Size(200, 66), cv::Size(40, 40)}) {
    const std::string msg = message_of([&] { ex.extract(noise(s.width, s.height)); });
    EXPECT_NE(msg.find("at least 67x67"), std::string::npos) << s << ": " << msg;
  }
  EXPECT_NO_THROW(ex.extract(noise(67, 67)));
}

TEST_P(BadInput, RejectsBadStereoImages) {
  Extractor ex({}, GetParam());
  EXPECT_NE(message_of([&] { ex.extract_stereo(noise(100, 100), cv::Mat()); }).find("right image is empty"),
            std::string::npos);
}

TEST_P(BadInput, NonContiguousRoiGivesTheSameFeaturesAsACopy) {
  const cv::Mat big = noise(400, 300, 7);
  const cv::Mat roi = big(cv::Rect(37, 21, 301, 203));
  ASSERT_FALSE(roi.isContinuous());
  Extractor ex({}, GetParam());
  const Features a = ex.extract(roi, LappingArea{0, 0});
  const Features b = ex.extract(roi.clone(), LappingArea{0, 0});
  ASSERT_GT(a.keypoints.size(), 100u);
  EXPECT_EQ(format_dump(a, roi.size()), format_dump(b, roi.size()));
}

TEST_P(BadInput, SmallImagesUseOnlyLevelsThatHoldACell) {
  // templ.png (100x130) crashes ORB-SLAM3 (negative usable width at level 7). orbgpu's
  // documented result: levels narrower or lower than 67 pixels contribute no keypoints.
  // (templ.png's few corners all lie in the 19-pixel border, so a textured image of the same
  // size checks the levels that do hold cells.)
  Extractor ex({}, GetParam());
  const cv::Mat templ = test::load_image("templ");
  if (!templ.empty()) {
    ASSERT_EQ(templ.size(), cv::Size(100, 130));
    const Features t = ex.extract(templ, LappingArea{0, 1000});
    EXPECT_EQ(t.keypoints.size(), 0u);
    EXPECT_TRUE(t.descriptors.empty());
  }
  const cv::Mat textured = noise(100, 130, 3);
  const Features f = ex.extract(textured, LappingArea{0, 1000});
  ASSERT_GT(f.keypoints.size(), 0u);
  int top_octave = 0;
  for (const cv::KeyPoint& k : f.keypoints) {
    const cv::Size level = ex.scales().level_size(textured.size(), k.octave);
    EXPECT_GE(std::min(level.width, level.height), 67) << "octave " << k.octave;
    top_octave = std::max(top_octave, k.octave);
  }
  EXPECT_EQ(top_octave, 2);  // 100x130 -> 83x108 -> 69x90 -> 58x75 (no cell) ...
  EXPECT_EQ(f.descriptors.rows, static_cast<int>(f.keypoints.size()));
}

TEST_P(BadInput, TallImagesGetOneInitialNode) {
  // ORB-SLAM3 indexes an empty node vector when a level is more than twice as high as wide.
  Extractor ex({}, GetParam());
  const Features f = ex.extract(noise(120, 400, 5), LappingArea{0, 0});
  EXPECT_GT(f.keypoints.size(), 0u);
}

INSTANTIATE_TEST_SUITE_P(CpuBackends, BadInput,
                         ::testing::Values(Backend::Reference, Backend::Portable),
                         [](const auto& info) { return to_string(info.param); });

TEST(BadConfig, EachSettingIsValidated) {
  auto msg = [](ExtractorConfig c) { return message_of([&] { Extractor ex(c); }); };
  ExtractorConfig c;
  c.nlevels = 0;
  EXPECT_NE(msg(c).find("nlevels"), std::string::npos);
  c = {};
  c.scale_factor = 1.0f;
  EXPECT_NE(msg(c).find("scale_factor"), std::string::npos);
  c.scale_factor = 0.5f;
  EXPECT_NE(msg(c).find("scale_factor"), std::string::npos);
  c.scale_factor = std::numeric_limits<float>::quiet_NaN();
  EXPECT_NE(msg(c).find("scale_factor"), std::string::npos);
  c = {};
  c.nfeatures = 0;
  EXPECT_NE(msg(c).find("nfeatures"), std::string::npos);
  c.nfeatures = -5;
  EXPECT_NE(msg(c).find("nfeatures"), std::string::npos);
  c = {};
  c.ini_th_fast = 256;
  EXPECT_NE(msg(c).find("ini_th_fast"), std::string::npos);
  c = {};
  c.min_th_fast = -1;
  EXPECT_NE(msg(c).find("min_th_fast"), std::string::npos);
}

TEST(BadConfig, UnknownBackendName) {
  EXPECT_THROW(parse_backend("gpu"), std::invalid_argument);
  EXPECT_EQ(parse_backend("CUDA"), Backend::Cuda);
}

TEST(BadConfig, CudaWithoutADeviceIsAClearError) {
  if (cuda_available()) GTEST_SKIP() << "a CUDA device is present";
  try {
    Extractor ex({}, Backend::Cuda);
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("CUDA"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace orbgpu
