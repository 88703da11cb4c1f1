// orbgpu-slam's FeaturePipeline reads the left extraction's, the right extraction's and stereo
// matching's times from the host backends' timed Extractor::extract_stereo: its features must
// stay exactly the untimed call's, and its total covers the parts.
#include <cstring>
#include <vector>

#include <gtest/gtest.h>

#include "orbgpu/extractor.hpp"
#include "slam/feature_pipeline.hpp"
#include "support/synthetic_images.hpp"

namespace {

using orbgpu::Backend;

void expect_same_bits(const orbgpu::Features& a, const orbgpu::Features& b, const char* image) {
  ASSERT_EQ(a.keypoints.size(), b.keypoints.size()) << image;
  EXPECT_EQ(a.mono_count, b.mono_count) << image;
  for (std::size_t i = 0; i < a.keypoints.size(); ++i) {
    const cv::KeyPoint &p = a.keypoints[i], &q = b.keypoints[i];
    const float fp[] = {p.pt.x, p.pt.y, p.size, p.angle, p.response}, fq[] = {q.pt.x, q.pt.y, q.size, q.angle, q.response};
    EXPECT_EQ(std::memcmp(fp, fq, sizeof fp), 0) << image << " keypoint " << i;
    EXPECT_EQ(p.octave, q.octave) << image << " keypoint " << i;
  }
  ASSERT_EQ(a.descriptors.size(), b.descriptors.size()) << image;
  EXPECT_EQ(cv::norm(a.descriptors, b.descriptors, cv::NORM_HAMMING), 0) << image;
}

void expect_same_floats(const std::vector<float>& a, const std::vector<float>& b, const char* what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(float)), 0) << what;
}

class FeaturePipelineSplit : public ::testing::TestWithParam<Backend> {};

TEST_P(FeaturePipelineSplit, GivesExtractStereosBitsAndItsStageTimes) {
  const orbgpu::ExtractorConfig config;
  const orbgpu::StereoCalibration calibration{435.2f, 47.872f};
  orbgpu::Extractor extractor(config, GetParam());
  orbgpu::tools::FeaturePipeline pipeline(config, GetParam());
  ASSERT_FALSE(pipeline.pipelined());
  pipeline.set_calibration(calibration);
  for (const int seed : {3, 8}) {
    const auto [left, right] = orbgpu::test::shifted_pair(640, 400, seed);
    const orbgpu::StereoFeatures expected = extractor.extract_stereo(left, right, calibration);
    pipeline.submit(left, right);
    orbgpu::tools::FeaturePipeline::Times times;
    const orbgpu::StereoFeatures got = pipeline.take(times);
    expect_same_bits(got.left, expected.left, "left");
    expect_same_bits(got.right, expected.right, "right");
    expect_same_floats(got.matches.u_right, expected.matches.u_right, "u_right");
    expect_same_floats(got.matches.depth, expected.matches.depth, "depth");
    ASSERT_GT(expected.left.keypoints.size(), 100u);
    int matched = 0;
    for (const float d : got.matches.depth) matched += d > 0 ? 1 : 0;
    EXPECT_GT(matched, 50) << "seed " << seed;
    ASSERT_TRUE(times.left_ms && times.right_ms && times.stereo_matching_ms);
    EXPECT_GT(*times.left_ms, 0.0);
    EXPECT_GT(*times.right_ms, 0.0);
    EXPECT_GT(*times.stereo_matching_ms, 0.0);
    EXPECT_LE(*times.left_ms + *times.right_ms + *times.stereo_matching_ms, times.total_ms);
  }
}

TEST_P(FeaturePipelineSplit, BadPairsAreErrorsAsInExtractStereo) {
  orbgpu::tools::FeaturePipeline pipeline(orbgpu::ExtractorConfig{}, GetParam());
  pipeline.set_calibration(orbgpu::StereoCalibration{435.2f, 47.872f});
  orbgpu::tools::FeaturePipeline::Times times;
  EXPECT_THROW(pipeline.take(times), std::logic_error);
  pipeline.submit(orbgpu::test::textured_image(320, 240, 1), orbgpu::test::textured_image(300, 240, 2));
  EXPECT_THROW(pipeline.take(times), std::invalid_argument);
  EXPECT_FALSE(pipeline.pending());
  pipeline.set_calibration(orbgpu::StereoCalibration{});
  const auto [left, right] = orbgpu::test::shifted_pair(320, 240, 4);
  pipeline.submit(left, right);
  EXPECT_THROW(pipeline.take(times), std::invalid_argument);
}

INSTANTIATE_TEST_SUITE_P(HostBackends, FeaturePipelineSplit, ::testing::Values(Backend::Reference, Backend::Portable),
                         [](const auto& info) { return orbgpu::to_string(info.param); });

}  // namespace
