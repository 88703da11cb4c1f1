// Totals and per-frame records of AgreementAccumulator.
#include <gtest/gtest.h>

#include "features_builder.hpp"
#include "orbgpu/agreement.hpp"

namespace orbgpu {
namespace {

using test::copy_of;
using test::make_features;

TEST(AgreementAccumulator, AddsCountsAndWeighsFramesBySize) {
  const Features big = make_features(30, 3);
  Features big_changed = copy_of(big);
  big_changed.descriptors.at<std::uint8_t>(0, 0) ^= 1;
  const Features small = make_features(10, 2, 9);

  AgreementAccumulator accumulator(5);
  accumulator.add("big", compare_features(big, big_changed));
  accumulator.add("small", compare_features(small, copy_of(small)));
  accumulator.skip("broken.png", "cannot decode");

  const FrameAgreement& t = accumulator.total();
  EXPECT_EQ(t.reference_count, 40);
  EXPECT_EQ(t.candidate_count, 40);
  EXPECT_EQ(t.rows, 40);
  EXPECT_EQ(t.identical_rows, 39);
  EXPECT_DOUBLE_EQ(t.identical_row_rate(), 39.0 / 40.0);  // not the mean of the frame rates
  EXPECT_EQ(t.equal_bits, 256 * 40 - 1);
  EXPECT_EQ(t.hamming_histogram[0], 39);
  EXPECT_EQ(t.hamming_histogram[1], 1);
  ASSERT_EQ(t.per_octave.size(), 3u);
  EXPECT_EQ(t.per_octave[0].reference_count, 10 + 5);
  EXPECT_EQ(t.per_octave[2].reference_count, 10);
  EXPECT_FALSE(t.identical());

  ASSERT_EQ(accumulator.frames().size(), 2u);
  EXPECT_EQ(accumulator.frames()[0].name, "big");
  EXPECT_EQ(accumulator.frames()[1].agreement.rows, 10);
  ASSERT_EQ(t.mismatches.size(), 1u);
  EXPECT_EQ(t.mismatches[0].frame, "big");
  EXPECT_EQ(accumulator.frames()[0].agreement.mismatches[0].frame, "big");
  ASSERT_EQ(accumulator.skipped().size(), 1u);
  EXPECT_EQ(accumulator.skipped()[0].name, "broken.png");
  EXPECT_EQ(accumulator.skipped()[0].reason, "cannot decode");
}

TEST(AgreementAccumulator, LimitsTheTotalMismatchList) {
  const Features a = make_features(20);
  Features b = copy_of(a);
  for (int row = 0; row < 4; ++row) b.descriptors.at<std::uint8_t>(row, 5) ^= 4;
  AgreementAccumulator accumulator(6);
  for (int frame = 0; frame < 3; ++frame) accumulator.add("f" + std::to_string(frame), compare_features(a, b));
  EXPECT_EQ(accumulator.total().mismatch_count, 12);
  ASSERT_EQ(accumulator.total().mismatches.size(), 6u);
  EXPECT_EQ(accumulator.total().mismatches[5].frame, "f1");
}

TEST(AgreementAccumulator, EmptyIsIdentical) {
  const AgreementAccumulator accumulator;
  EXPECT_TRUE(accumulator.total().identical());
  EXPECT_TRUE(accumulator.frames().empty());
}

}  // namespace
}  // namespace orbgpu
