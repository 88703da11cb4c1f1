// Extractor::extract_stereo with ExtractionTimes: the same features as the untimed call, and
// each stage's time where the backend runs the stages apart (host backends); never stale
// parts from an earlier call or from a call that threw.
#include <stdexcept>

#include <gtest/gtest.h>

#include "orbgpu/dump.hpp"
#include "orbgpu/extractor.hpp"
#include "orbgpu/stereo_dump.hpp"
#include "support/synthetic_images.hpp"

namespace {

using orbgpu::Backend;
using orbgpu::ExtractionTimes;

const orbgpu::StereoCalibration kCalibration{435.2f, 47.872f};

void expect_same_pair(const orbgpu::StereoFeatures& expected, const orbgpu::StereoFeatures& got, cv::Size size) {
  EXPECT_EQ(orbgpu::format_dump(got.left, size), orbgpu::format_dump(expected.left, size));
  EXPECT_EQ(orbgpu::format_dump(got.right, size), orbgpu::format_dump(expected.right, size));
  EXPECT_EQ(orbgpu::format_stereo_dump(got, size, kCalibration), orbgpu::format_stereo_dump(expected, size, kCalibration));
}

class HostExtractionTimes : public ::testing::TestWithParam<Backend> {};

TEST_P(HostExtractionTimes, CalibratedPairTimesEachStageAndKeepsTheBits) {
  orbgpu::Extractor untimed({}, GetParam()), timed({}, GetParam());
  for (const int seed : {3, 8}) {
    const auto [left, right] = orbgpu::test::shifted_pair(640, 400, seed);
    const orbgpu::StereoFeatures expected = untimed.extract_stereo(left, right, kCalibration);
    ExtractionTimes times;
    const orbgpu::StereoFeatures got = timed.extract_stereo(left, right, kCalibration, times);
    ASSERT_GT(expected.left.keypoints.size(), 100u);
    expect_same_pair(expected, got, left.size());
    ASSERT_TRUE(times.left_ms && times.right_ms && times.stereo_matching_ms);
    EXPECT_GT(*times.left_ms, 0.0);
    EXPECT_GT(*times.right_ms, 0.0);
    EXPECT_GT(*times.stereo_matching_ms, 0.0);
    EXPECT_LE(*times.left_ms + *times.right_ms + *times.stereo_matching_ms, times.total_ms);
    // The pyramids the timed call leaves are the untimed call's too.
    for (const int image : {0, 1}) {
      const auto a = untimed.stereo_pyramid(image), b = timed.stereo_pyramid(image);
      ASSERT_EQ(a.size(), b.size());
      for (std::size_t l = 0; l < a.size(); ++l) EXPECT_EQ(cv::norm(a[l], b[l], cv::NORM_INF), 0) << image << " " << l;
    }
  }
}

TEST_P(HostExtractionTimes, PairWithoutCalibrationHasNoMatchingTime) {
  orbgpu::Extractor untimed({}, GetParam()), timed({}, GetParam());
  const auto [left, right] = orbgpu::test::shifted_pair(320, 240, 5);
  const orbgpu::LappingArea lap = orbgpu::LappingArea::monocular();
  const orbgpu::StereoFeatures expected = untimed.extract_stereo(left, right, lap, lap);
  ExtractionTimes times;
  times.stereo_matching_ms = 1.0;  // a stale value the call must clear
  const orbgpu::StereoFeatures got = timed.extract_stereo(left, right, lap, lap, times);
  EXPECT_EQ(orbgpu::format_dump(got.left, left.size()), orbgpu::format_dump(expected.left, left.size()));
  EXPECT_EQ(orbgpu::format_dump(got.right, right.size()), orbgpu::format_dump(expected.right, right.size()));
  ASSERT_TRUE(times.left_ms && times.right_ms);
  EXPECT_FALSE(times.stereo_matching_ms);
  EXPECT_LE(*times.left_ms + *times.right_ms, times.total_ms);
}

TEST_P(HostExtractionTimes, AFailedCallLeavesNoTimes) {
  orbgpu::Extractor ex({}, GetParam());
  const auto [left, right] = orbgpu::test::shifted_pair(320, 240, 4);
  ExtractionTimes times;
  ex.extract_stereo(left, right, kCalibration, times);
  ASSERT_TRUE(times.left_ms);
  EXPECT_THROW(ex.extract_stereo(left, orbgpu::test::textured_image(300, 240, 2), kCalibration, times),
               std::invalid_argument);
  EXPECT_EQ(times.total_ms, 0.0);
  EXPECT_FALSE(times.left_ms || times.right_ms || times.stereo_matching_ms);
  times.total_ms = 7.0;
  EXPECT_THROW(ex.extract_stereo(left, right, orbgpu::StereoCalibration{}, times), std::invalid_argument);
  EXPECT_EQ(times.total_ms, 0.0);
  EXPECT_THROW(ex.extract_stereo(left, cv::Mat(), orbgpu::LappingArea{}, orbgpu::LappingArea{}, times),
               std::invalid_argument);
  EXPECT_FALSE(times.left_ms || times.right_ms || times.stereo_matching_ms);
}

INSTANTIATE_TEST_SUITE_P(HostBackends, HostExtractionTimes, ::testing::Values(Backend::Reference, Backend::Portable),
                         [](const auto& info) { return orbgpu::to_string(info.param); });

}  // namespace
