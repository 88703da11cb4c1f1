// The figures of compare_features on constructed cases.
#include <cmath>
#include <stdexcept>
#include <utility>

#include <gtest/gtest.h>

#include "features_builder.hpp"
#include "orbgpu/agreement.hpp"

namespace orbgpu {
namespace {

using test::copy_of;
using test::make_features;

constexpr int kN = 40;

void flip_bit(Features& f, int row, int bit) {
  f.descriptors.at<std::uint8_t>(row, bit / 8) ^= static_cast<std::uint8_t>(1u << (bit % 8));
}

void swap_rows(Features& f, int a, int b) {
  std::swap(f.keypoints[static_cast<size_t>(a)], f.keypoints[static_cast<size_t>(b)]);
  const cv::Mat row_a = f.descriptors.row(a).clone();
  f.descriptors.row(b).copyTo(f.descriptors.row(a));
  row_a.copyTo(f.descriptors.row(b));
}

TEST(CompareFeatures, IdenticalResultsAgreeFully) {
  const Features a = make_features(kN);
  const FrameAgreement f = compare_features(a, copy_of(a));
  EXPECT_TRUE(f.identical());
  EXPECT_EQ(f.reference_count, kN);
  EXPECT_EQ(f.candidate_count, kN);
  EXPECT_EQ(f.rows, kN);
  EXPECT_EQ(f.exact_same_index, kN);
  EXPECT_EQ(f.exact_matched, kN);
  EXPECT_EQ(f.position_matched, kN);
  EXPECT_EQ(f.identical_descriptors, kN);
  EXPECT_EQ(f.identical_rows, kN);
  EXPECT_EQ(f.equal_bits, 256 * kN);
  EXPECT_EQ(f.hamming_histogram[0], kN);
  EXPECT_DOUBLE_EQ(f.exact_same_index_rate(), 1.0);
  EXPECT_DOUBLE_EQ(f.exact_matched_rate(), 1.0);
  EXPECT_DOUBLE_EQ(f.bit_agreement(), 1.0);
  EXPECT_DOUBLE_EQ(f.identical_descriptor_rate(), 1.0);
  EXPECT_DOUBLE_EQ(f.identical_row_rate(), 1.0);
  EXPECT_EQ(f.mismatch_count, 0);
  EXPECT_TRUE(f.mismatches.empty());
}

TEST(CompareFeatures, EmptyResultsAgreeFully) {
  const FrameAgreement f = compare_features(Features{}, Features{});
  EXPECT_TRUE(f.identical());
  EXPECT_DOUBLE_EQ(f.exact_matched_rate(), 1.0);
  EXPECT_DOUBLE_EQ(f.bit_agreement(), 1.0);
  EXPECT_TRUE(f.per_octave.empty());
}

TEST(CompareFeatures, AShiftedKeypointIsMissingAndExtra) {
  const Features a = make_features(kN);
  Features b = copy_of(a);
  b.keypoints[5].pt.x = std::nextafter(b.keypoints[5].pt.x, 1e9f);  // one ulp is a difference
  const FrameAgreement f = compare_features(a, b);
  EXPECT_FALSE(f.identical());
  EXPECT_EQ(f.position_matched, kN - 1);
  EXPECT_EQ(f.exact_matched, kN - 1);
  EXPECT_EQ(f.exact_same_index, kN - 1);
  EXPECT_EQ(f.identical_rows, kN - 1);
  EXPECT_DOUBLE_EQ(f.position_rate(), (kN - 1.0) / kN);
  EXPECT_DOUBLE_EQ(f.bit_agreement(), 1.0);  // over the position-matched keypoints only
  ASSERT_EQ(f.mismatch_count, 2);
  ASSERT_EQ(f.mismatches.size(), 2u);
  EXPECT_EQ(f.mismatches[0].kind, MismatchKind::Missing);
  EXPECT_EQ(f.mismatches[0].reference_index, 5);
  EXPECT_EQ(f.mismatches[0].candidate_index, -1);
  EXPECT_EQ(f.mismatches[0].reference.pt.x, a.keypoints[5].pt.x);
  EXPECT_EQ(f.mismatches[1].kind, MismatchKind::Extra);
  EXPECT_EQ(f.mismatches[1].candidate_index, 5);
  EXPECT_EQ(f.mismatches[1].candidate.pt.x, b.keypoints[5].pt.x);
}

TEST(CompareFeatures, ADifferentAngleIsAPositionMatchButNotExact) {
  const Features a = make_features(kN);
  Features b = copy_of(a);
  b.keypoints[7].angle += 0.25f;
  const FrameAgreement f = compare_features(a, b);
  EXPECT_EQ(f.position_matched, kN);
  EXPECT_EQ(f.exact_matched, kN - 1);
  EXPECT_EQ(f.exact_same_index, kN - 1);
  EXPECT_EQ(f.identical_descriptors, kN);
  ASSERT_EQ(f.mismatches.size(), 1u);
  EXPECT_EQ(f.mismatches[0].kind, MismatchKind::AttributesDiffer);
  EXPECT_EQ(f.mismatches[0].hamming, 0);
  EXPECT_EQ(f.mismatches[0].candidate.angle, b.keypoints[7].angle);
}

TEST(CompareFeatures, OneFlippedDescriptorBit) {
  const Features a = make_features(kN);
  Features b = copy_of(a);
  flip_bit(b, 3, 100);
  const FrameAgreement f = compare_features(a, b);
  EXPECT_FALSE(f.identical());
  EXPECT_EQ(f.exact_same_index, kN);  // keypoints are untouched
  EXPECT_EQ(f.exact_matched, kN);
  EXPECT_EQ(f.identical_descriptors, kN - 1);
  EXPECT_EQ(f.identical_rows, kN - 1);
  EXPECT_EQ(f.equal_bits, 256 * kN - 1);
  EXPECT_DOUBLE_EQ(f.bit_agreement(), 1.0 - 1.0 / (256.0 * kN));
  EXPECT_DOUBLE_EQ(f.identical_descriptor_rate(), (kN - 1.0) / kN);
  EXPECT_EQ(f.hamming_histogram[0], kN - 1);
  EXPECT_EQ(f.hamming_histogram[1], 1);
  ASSERT_EQ(f.mismatches.size(), 1u);
  EXPECT_EQ(f.mismatches[0].kind, MismatchKind::DescriptorDiffers);
  EXPECT_EQ(f.mismatches[0].reference_index, 3);
  EXPECT_EQ(f.mismatches[0].hamming, 1);
}

TEST(CompareFeatures, MissingKeypointsCountAgainstTheLargerSide) {
  const Features a = make_features(kN);
  Features fewer = copy_of(a);
  fewer.keypoints.resize(kN - 3);
  fewer.descriptors = a.descriptors.rowRange(0, kN - 3).clone();
  fewer.mono_count = kN - 3;
  const FrameAgreement f = compare_features(a, fewer);
  EXPECT_EQ(f.reference_count, kN);
  EXPECT_EQ(f.candidate_count, kN - 3);
  EXPECT_EQ(f.rows, kN);
  EXPECT_EQ(f.exact_same_index, kN - 3);
  EXPECT_DOUBLE_EQ(f.exact_matched_rate(), (kN - 3.0) / kN);
  EXPECT_DOUBLE_EQ(f.identical_descriptor_rate(), 1.0);
  EXPECT_EQ(f.mismatch_count, 3);
  for (const KeypointMismatch& m : f.mismatches) EXPECT_EQ(m.kind, MismatchKind::Missing);

  // The other way round the same keypoints are extra.
  const FrameAgreement g = compare_features(fewer, a);
  EXPECT_DOUBLE_EQ(g.exact_matched_rate(), (kN - 3.0) / kN);
  EXPECT_EQ(g.mismatch_count, 3);
  for (const KeypointMismatch& m : g.mismatches) EXPECT_EQ(m.kind, MismatchKind::Extra);
}

TEST(CompareFeatures, ReorderingKeepsSetMatchesButNotSameIndexMatches) {
  const Features a = make_features(kN);
  Features b = copy_of(a);
  swap_rows(b, 2, 9);
  const FrameAgreement f = compare_features(a, b);
  EXPECT_FALSE(f.identical());
  EXPECT_EQ(f.exact_same_index, kN - 2);
  EXPECT_EQ(f.identical_rows, kN - 2);
  EXPECT_EQ(f.exact_matched, kN);
  EXPECT_EQ(f.position_matched, kN);
  EXPECT_EQ(f.identical_descriptors, kN);
  EXPECT_EQ(f.hamming_histogram[0], kN);
  ASSERT_EQ(f.mismatches.size(), 2u);
  EXPECT_EQ(f.mismatches[0].kind, MismatchKind::IndexDiffers);
  EXPECT_EQ(f.mismatches[0].reference_index, 2);
  EXPECT_EQ(f.mismatches[0].candidate_index, 9);
}

TEST(CompareFeatures, MonoCountIsPartOfIdentity) {
  const Features a = make_features(kN);
  Features b = copy_of(a);
  b.mono_count = kN - 1;
  const FrameAgreement f = compare_features(a, b);
  EXPECT_EQ(f.identical_rows, kN);
  EXPECT_FALSE(f.identical());
}

TEST(CompareFeatures, PerOctaveSplit) {
  const Features a = make_features(kN, 4);  // octave i % 4: ten keypoints each
  Features b = copy_of(a);
  flip_bit(b, 2, 0);                // octave 2: a descriptor
  b.keypoints[5].pt.y += 1.0f;      // octave 1: a position
  b.keypoints[7].response *= 2.0f;  // octave 3: an attribute
  const FrameAgreement f = compare_features(a, b);
  ASSERT_EQ(f.per_octave.size(), 4u);
  for (const OctaveAgreement& o : f.per_octave) {
    EXPECT_EQ(o.reference_count, 10);
    EXPECT_EQ(o.candidate_count, 10);
  }
  EXPECT_EQ(f.per_octave[0].exact_matched, 10);
  EXPECT_EQ(f.per_octave[0].identical_descriptors, 10);
  EXPECT_EQ(f.per_octave[1].position_matched, 9);
  EXPECT_EQ(f.per_octave[1].exact_matched, 9);
  EXPECT_DOUBLE_EQ(f.per_octave[1].position_rate(), 0.9);
  EXPECT_EQ(f.per_octave[2].exact_matched, 10);
  EXPECT_EQ(f.per_octave[2].identical_descriptors, 9);
  EXPECT_DOUBLE_EQ(f.per_octave[2].bit_agreement(), 1.0 - 1.0 / 2560.0);
  EXPECT_EQ(f.per_octave[3].position_matched, 10);
  EXPECT_EQ(f.per_octave[3].exact_matched, 9);
  EXPECT_DOUBLE_EQ(f.per_octave[3].exact_matched_rate(), 0.9);
}

TEST(CompareFeatures, HammingHistogram) {
  const Features a = make_features(kN);
  Features b = copy_of(a);
  for (const int bit : {3, 77, 200}) flip_bit(b, 1, bit);
  for (const int bit : {0, 1, 2}) flip_bit(b, 4, bit);
  cv::bitwise_not(b.descriptors.row(6), b.descriptors.row(6));  // all 256 bits
  const FrameAgreement f = compare_features(a, b);
  EXPECT_EQ(f.hamming_histogram[0], kN - 3);
  EXPECT_EQ(f.hamming_histogram[3], 2);
  EXPECT_EQ(f.hamming_histogram[256], 1);
  std::int64_t pairs = 0;
  for (const std::int64_t count : f.hamming_histogram) pairs += count;
  EXPECT_EQ(pairs, f.position_matched);
  EXPECT_EQ(f.equal_bits, 256 * kN - 3 - 3 - 256);
  EXPECT_EQ(f.identical_descriptors, kN - 3);
}

TEST(CompareFeatures, KeepsOnlyTheFirstMismatches) {
  const Features a = make_features(kN);
  Features b = copy_of(a);
  for (int row = 0; row < 5; ++row) flip_bit(b, row, 10);
  CompareOptions options;
  options.max_mismatches = 2;
  const FrameAgreement f = compare_features(a, b, options);
  EXPECT_EQ(f.mismatch_count, 5);
  ASSERT_EQ(f.mismatches.size(), 2u);
  EXPECT_EQ(f.mismatches[1].reference_index, 1);
}

TEST(CompareFeatures, DuplicatePositionsPairInOutputOrder) {
  Features a = make_features(4, 1);
  a.keypoints[2].pt = a.keypoints[1].pt;  // two keypoints at one position
  Features b = copy_of(a);
  const KeypointPairing pairing = pair_by_position(a, b);
  EXPECT_EQ(pairing.candidate_of_reference, (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(pairing.reference_of_candidate, (std::vector<int>{0, 1, 2, 3}));
  EXPECT_TRUE(compare_features(a, b).identical());
}

TEST(CompareFeatures, RejectsDescriptorsThatDoNotFitTheKeypoints) {
  const Features a = make_features(kN);
  Features b = copy_of(a);
  b.descriptors = b.descriptors.rowRange(0, kN - 1).clone();
  EXPECT_THROW(compare_features(a, b), std::invalid_argument);
}

}  // namespace
}  // namespace orbgpu
