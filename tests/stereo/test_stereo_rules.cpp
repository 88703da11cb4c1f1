// The matcher's rules in isolation (docs/algorithm.md S.2.5, S.3, S.7.2) and its handling of
// bad input, on both host matchers.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "orbgpu/arith/stereo.hpp"
#include "orbgpu/extractor.hpp"
#include "stereo/stereo_inputs.hpp"
#include "support/imgcodecs_decoder.hpp"
#include "support/stereo_golden.hpp"

namespace orbgpu::test {
namespace {

using arith::bits_to_float;
using arith::float_to_bits;

TEST(StereoRules, MaxDisparityIsTwoFloatDivisions) {
  // S.2.5: maxD = fl(bf / fl(bf / fx)), one ulp below fx for the chess rig.
  EXPECT_EQ(float_to_bits(arith::stereo_max_disparity(435.2f, 47.872f)), 0x43d9999au);
  EXPECT_EQ(float_to_bits(arith::stereo_max_disparity(std::strtof("510.062", nullptr),
                                                      std::strtof("56.10682", nullptr))),
            0x43ff07efu);
  EXPECT_EQ(float_to_bits(std::strtof("510.062", nullptr)), 0x43ff07f0u);
  EXPECT_EQ(arith::stereo_max_disparity(60.0f, 6.6f), 60.0f);
}

TEST(StereoRules, Constants) {
  EXPECT_EQ(float_to_bits(arith::stereo_outlier_ratio()), 0x40066666u);
  EXPECT_EQ(arith::stereo_outlier_ratio(), 1.5f * 1.4f);
  EXPECT_EQ(float_to_bits(arith::stereo_zero_disparity()), 0x3c23d70au);
  EXPECT_EQ(arith::kStereoThOrb, 75);
}

TEST(StereoRules, LevelCoordinatesRoundHalvesAwayFromZero) {
  EXPECT_EQ(arith::round_half_away(22.5f), 23);
  EXPECT_EQ(arith::round_half_away(23.5f), 24);
  EXPECT_EQ(arith::round_half_away(22.4999981f), 22);
  EXPECT_NE(arith::round_half_away(22.5f), arith::round_even(22.5f));
}

TEST(StereoRules, RowBandUsesFloorAndCeilOfFloatSums) {
  const arith::RowBand b = arith::stereo_row_band(22.8f, 1.0f);
  EXPECT_EQ(b.top, 20);
  EXPECT_EQ(b.bottom, 25);
  const arith::RowBand c = arith::stereo_row_band(100.0f, 1.72799993f);  // s[3] for 1.2
  EXPECT_EQ(c.top, 96);
  EXPECT_EQ(c.bottom, 104);
  // The left row is the truncation of y.
  EXPECT_EQ(arith::stereo_left({10.0f, 22.8f, 0}, 100.0f).row, 22);
}

TEST(StereoRules, CandidateTiesGoToTheLowestIndex) {
  const arith::StereoCandidate a{30, 7}, b{30, 3}, c{29, 9};
  EXPECT_EQ(arith::better_candidate(a, b).index, 3);
  EXPECT_EQ(arith::better_candidate(b, a).index, 3);
  EXPECT_EQ(arith::better_candidate(a, c).index, 9);
  EXPECT_EQ(arith::better_candidate(arith::no_stereo_candidate(), a).index, 7);
}

TEST(StereoRules, FirstSadMinimumAndEdgeRejection) {
  const int interior[11] = {9, 8, 7, 3, 5, 3, 6, 7, 8, 9, 9};
  EXPECT_EQ(arith::first_sad_minimum(interior), 3);
  const int edge[11] = {1, 8, 7, 3, 5, 1, 6, 7, 8, 9, 9};
  EXPECT_EQ(arith::first_sad_minimum(edge), 0);
}

// S.7.2: the median rule on recorded SAD lists.
struct MedianCase {
  std::vector<int> sads;
  int median;
  std::uint32_t threshold_bits;
  std::vector<int> removed;
};

TEST(StereoRules, MedianRuleVectors) {
  const std::vector<MedianCase> cases = {
      {{400, 10, 300, 100, 200}, 200, 0x43d1ffffu, {}},
      {{7, 1, 3, 5}, 5, 0x41280000u, {}},
      {{1, 3, 5, 7, 11, 20}, 7, 0x416b3332u, {20}},
      {{0, 0, 0, 9}, 0, 0x00000000u, {0, 0, 0, 9}},
      {{540, 1134, 1133}, 1133, 0x4514b4ccu, {}},
      {{540, 540, 1134, 1133, 100}, 540, 0x448dc000u, {1134}},
      {{10, 10, 21}, 10, 0x41a80000u, {21}},
  };
  for (const MedianCase& c : cases) {
    std::vector<stereo::RecordedMatch> recorded;
    for (size_t i = 0; i < c.sads.size(); ++i) recorded.push_back({c.sads[i], static_cast<int>(i)});
    const int median = stereo::median_sad(recorded);
    EXPECT_EQ(median, c.median);
    const float threshold = arith::stereo_outlier_threshold(median);
    EXPECT_EQ(float_to_bits(threshold), c.threshold_bits) << "median " << median;
    std::vector<int> removed;
    for (int s : c.sads)
      if (arith::stereo_outlier(s, threshold)) removed.push_back(s);
    std::sort(removed.begin(), removed.end());
    EXPECT_EQ(removed, c.removed) << "median " << median;
  }
}

TEST(StereoRules, HistogramMedianEqualsTheSortedElement) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 1 + static_cast<int>(rng() % 700);
    std::uniform_int_distribution<int> value(0, trial % 3 == 0 ? 40 : arith::kSadMax);
    std::vector<stereo::RecordedMatch> recorded;
    std::vector<int> sorted;
    for (int i = 0; i < n; ++i) {
      recorded.push_back({value(rng), i});
      sorted.push_back(recorded.back().sad);
    }
    std::sort(sorted.begin(), sorted.end());
    ASSERT_EQ(stereo::median_sad(recorded), sorted[static_cast<size_t>(n / 2)]) << "n " << n;
  }
}

TEST(StereoRules, ZeroDisparitySubstitute) {
  // A match exactly at zero disparity keeps uRight = fl(dbl(uL) - 0.01), depth bf / 0.01f.
  const float scale[1] = {1.0f};
  const float inv[1] = {1.0f};
  const arith::StereoParams p{47.872f, 435.2f, scale, inv};
  const arith::StereoLeft l = arith::stereo_left({100.0f, 50.0f, 0}, p.max_d);
  const arith::StereoWindow w{arith::StereoStatus::Recorded, 0, 100, 50, 100};
  const int sads[11] = {50, 40, 30, 20, 10, 5, 10, 20, 30, 40, 50};
  const arith::StereoResult r = arith::finish_stereo_match(l, w, sads, p);
  ASSERT_EQ(r.status, arith::StereoStatus::Recorded);
  EXPECT_EQ(r.u_right, static_cast<float>(100.0 - 0.01));
  EXPECT_EQ(r.depth, 47.872f / 0.01f);
  EXPECT_EQ(r.sad, 5);
}

TEST(StereoRules, NegativeDisparityAndMaxDisparityAreRejected) {
  const float scale[1] = {1.0f};
  const float inv[1] = {1.0f};
  const int sads[11] = {50, 40, 30, 20, 10, 5, 10, 20, 30, 40, 50};
  const arith::StereoParams p{47.872f, 20.0f, scale, inv};
  const arith::StereoWindow behind{arith::StereoStatus::Recorded, 0, 100, 50, 101};
  EXPECT_EQ(arith::finish_stereo_match(arith::stereo_left({100.0f, 50.0f, 0}, 20.0f), behind, sads, p).status,
            arith::StereoStatus::Unmatched);
  const arith::StereoWindow at_max{arith::StereoStatus::Recorded, 0, 100, 50, 80};
  EXPECT_EQ(arith::finish_stereo_match(arith::stereo_left({100.0f, 50.0f, 0}, 20.0f), at_max, sads, p).status,
            arith::StereoStatus::Unmatched);  // disparity == maxD: the window is half-open
  const arith::StereoWindow inside{arith::StereoStatus::Recorded, 0, 100, 50, 81};
  EXPECT_EQ(arith::finish_stereo_match(arith::stereo_left({100.0f, 50.0f, 0}, 20.0f), inside, sads, p).status,
            arith::StereoStatus::Recorded);
}

class StereoBadInput : public ::testing::TestWithParam<Backend> {};

cv::Mat aloe(bool right) {
  const StereoGolden& g = stereo_goldens()[3];  // aloe_752
  return load_stereo_image(g, right);
}

TEST_P(StereoBadInput, UnequalSizesAreRejected) {
  const cv::Mat l = aloe(false), r = aloe(true);
  ASSERT_FALSE(l.empty());
  Extractor ex(ExtractorConfig{}, GetParam());
  try {
    ex.extract_stereo(l, r(cv::Rect(0, 0, 700, 480)), StereoCalibration{435.2f, 47.872f});
    FAIL() << "unequal sizes were accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("equal sizes"), std::string::npos) << e.what();
  }
}

TEST_P(StereoBadInput, BadCalibrationIsRejected) {
  const cv::Mat l = aloe(false), r = aloe(true);
  Extractor ex(ExtractorConfig{}, GetParam());
  for (const StereoCalibration c : {StereoCalibration{0.0f, 47.0f}, StereoCalibration{435.0f, -1.0f},
                                    StereoCalibration{std::numeric_limits<float>::quiet_NaN(), 47.0f},
                                    StereoCalibration{435.0f, std::numeric_limits<float>::infinity()}})
    EXPECT_THROW(ex.extract_stereo(l, r, c), std::invalid_argument);
}

TEST_P(StereoBadInput, NoLeftKeypointsGivesEmptyArrays) {
  const cv::Mat flat(480, 752, CV_8UC1, cv::Scalar(128));
  Extractor ex(ExtractorConfig{}, GetParam());
  const StereoFeatures s = ex.extract_stereo(flat, aloe(true), StereoCalibration{435.2f, 47.872f});
  EXPECT_TRUE(s.left.keypoints.empty());
  EXPECT_FALSE(s.right.keypoints.empty());
  EXPECT_TRUE(s.matches.u_right.empty());
  EXPECT_TRUE(s.matches.depth.empty());
}

TEST_P(StereoBadInput, NoRightKeypointsLeavesEveryKeypointUnmatched) {
  const cv::Mat flat(480, 752, CV_8UC1, cv::Scalar(128));
  Extractor ex(ExtractorConfig{}, GetParam());
  const StereoFeatures s = ex.extract_stereo(aloe(false), flat, StereoCalibration{435.2f, 47.872f});
  ASSERT_FALSE(s.left.keypoints.empty());
  ASSERT_EQ(s.matches.u_right.size(), s.left.keypoints.size());
  for (size_t i = 0; i < s.matches.u_right.size(); ++i) {
    EXPECT_EQ(s.matches.u_right[i], -1.0f);
    EXPECT_EQ(s.matches.depth[i], -1.0f);
  }
}

TEST_P(StereoBadInput, IdenticalImagesMatchNothingAfterTheMedianTest) {
  // Every SAD is 0, so the median is 0 and every recorded match is removed (S.3.9).
  Extractor ex(ExtractorConfig{}, GetParam());
  const cv::Mat l = aloe(false);
  const StereoFeatures s = ex.extract_stereo(l, l.clone(), StereoCalibration{435.2f, 47.872f});
  ASSERT_FALSE(s.left.keypoints.empty());
  for (float u : s.matches.u_right) EXPECT_EQ(u, -1.0f);
}

TEST_P(StereoBadInput, MatcherRejectsForeignInputs) {
  const cv::Mat l = aloe(false), r = aloe(true);
  Extractor ex(ExtractorConfig{}, GetParam());
  StereoFeatures s = ex.extract_stereo(l, r, StereoCalibration{435.2f, 47.872f});
  const auto lp = ex.stereo_pyramid(0), rp = ex.stereo_pyramid(1);
  const StereoCalibration c{435.2f, 47.872f};
  const StereoMatcher m = GetParam() == Backend::Reference ? StereoMatcher::Reference : StereoMatcher::Portable;
  // The standalone matcher reproduces extract_stereo's matches.
  const StereoMatches again = match_stereo(s.left, s.right, lp, rp, ex.scales(), c, m);
  EXPECT_EQ(again.u_right, s.matches.u_right);
  EXPECT_EQ(again.depth, s.matches.depth);
  // A pyramid of the wrong depth, a keypoint off the image, descriptors of the wrong shape.
  EXPECT_THROW(match_stereo(s.left, s.right, {lp.begin(), lp.end() - 1}, rp, ex.scales(), c, m),
               std::invalid_argument);
  Features bad = s.left;
  bad.keypoints[0].pt.y = 5000.0f;
  EXPECT_THROW(match_stereo(bad, s.right, lp, rp, ex.scales(), c, m), std::invalid_argument);
  bad = s.left;
  bad.keypoints[0].octave = 8;
  EXPECT_THROW(match_stereo(bad, s.right, lp, rp, ex.scales(), c, m), std::invalid_argument);
  bad = s.left;
  bad.descriptors = bad.descriptors.rowRange(0, 3).clone();
  EXPECT_THROW(match_stereo(bad, s.right, lp, rp, ex.scales(), c, m), std::invalid_argument);
  // A keypoint whose windows would leave its level.
  bad = s.left;
  bad.keypoints[0].pt = cv::Point2f(2.0f, 2.0f);
  bad.keypoints[0].octave = 0;
  Features right = s.right;
  right.keypoints[0].pt = cv::Point2f(1.0f, 2.0f);
  right.keypoints[0].octave = 0;
  s.right.descriptors.row(0).copyTo(right.descriptors.row(0));
  bad.descriptors.row(0).setTo(0);
  right.descriptors.row(0).setTo(0);
  EXPECT_THROW(match_stereo(bad, right, lp, rp, ex.scales(), c, m), std::invalid_argument);
}

INSTANTIATE_TEST_SUITE_P(HostBackends, StereoBadInput,
                         ::testing::Values(Backend::Reference, Backend::Portable),
                         [](const auto& info) { return to_string(info.param); });

}  // namespace
}  // namespace orbgpu::test
