// compare_stereo_matches and StereoAgreementTotals on hand-built stereo results.
#include <cmath>
#include <limits>
#include <stdexcept>

#include <gtest/gtest.h>

#include "orbgpu/stereo_agreement.hpp"

namespace orbgpu {
namespace {

StereoMatches matches(std::vector<float> u_right, std::vector<float> depth) {
  return StereoMatches{std::move(u_right), std::move(depth)};
}

// Five left keypoints, three matched.
StereoMatches sample() { return matches({100.5f, -1.0f, 40.25f, -1.0f, 7.0f}, {3.2f, -1.0f, 1.5f, -1.0f, 9.75f}); }

TEST(CompareStereoMatches, IdenticalResultsAgreeFully) {
  const StereoAgreement a = compare_stereo_matches(sample(), sample());
  EXPECT_EQ(a.reference_count, 5);
  EXPECT_EQ(a.candidate_count, 5);
  EXPECT_EQ(a.compared, 5);
  EXPECT_EQ(a.identical_entries, 5);
  EXPECT_EQ(a.reference_matched, 3);
  EXPECT_EQ(a.candidate_matched, 3);
  EXPECT_EQ(a.both_matched, 3);
  EXPECT_EQ(a.mismatch_count, 0);
  EXPECT_TRUE(a.mismatches.empty());
  EXPECT_DOUBLE_EQ(a.identical_rate(), 1.0);
  EXPECT_TRUE(a.identical());
}

TEST(CompareStereoMatches, EmptyResultsAgree) {
  const StereoAgreement a = compare_stereo_matches({}, {});
  EXPECT_EQ(a.compared, 0);
  EXPECT_DOUBLE_EQ(a.identical_rate(), 1.0);
  EXPECT_TRUE(a.identical());
}

TEST(CompareStereoMatches, OneUlpInDepthDiffers) {
  StereoMatches candidate = sample();
  candidate.depth[2] = std::nextafter(candidate.depth[2], 100.0f);
  const StereoAgreement a = compare_stereo_matches(sample(), candidate);
  EXPECT_EQ(a.identical_entries, 4);
  EXPECT_EQ(a.both_matched, 3);
  EXPECT_EQ(a.mismatch_count, 1);
  EXPECT_DOUBLE_EQ(a.identical_rate(), 4.0 / 5.0);
  EXPECT_FALSE(a.identical());
  ASSERT_EQ(a.mismatches.size(), 1u);
  const StereoMismatch& m = a.mismatches[0];
  EXPECT_EQ(m.index, 2);
  EXPECT_TRUE(m.frame.empty());
  ASSERT_TRUE(m.reference && m.candidate);
  EXPECT_EQ(m.reference->u_right, 40.25f);
  EXPECT_EQ(m.candidate->u_right, 40.25f);
  EXPECT_EQ(m.reference->depth, 1.5f);
  EXPECT_EQ(m.candidate->depth, candidate.depth[2]);
}

TEST(CompareStereoMatches, UrightDiffersAndMatchedOnOneSideOnly) {
  StereoMatches candidate = sample();
  candidate.u_right[0] = 100.75f;                    // both matched, different column
  candidate.u_right[1] = 12.0f;                      // matched by the candidate only
  candidate.depth[1] = 4.0f;
  candidate.u_right[4] = candidate.depth[4] = -1.0f; // matched by the reference only
  const StereoAgreement a = compare_stereo_matches(sample(), candidate);
  EXPECT_EQ(a.identical_entries, 2);
  EXPECT_EQ(a.reference_matched, 3);
  EXPECT_EQ(a.candidate_matched, 3);
  EXPECT_EQ(a.both_matched, 2);
  EXPECT_EQ(a.mismatch_count, 3);
  ASSERT_EQ(a.mismatches.size(), 3u);
  EXPECT_EQ(a.mismatches[0].index, 0);
  EXPECT_EQ(a.mismatches[1].index, 1);
  EXPECT_EQ(a.mismatches[1].reference->u_right, -1.0f);
  EXPECT_EQ(a.mismatches[1].candidate->u_right, 12.0f);
  EXPECT_EQ(a.mismatches[2].index, 4);
}

TEST(CompareStereoMatches, BitwiseNotNumericEquality) {
  // -0 == +0 numerically but not bitwise; NaN != NaN numerically but equal bitwise.
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const StereoAgreement zeros = compare_stereo_matches(matches({5.0f}, {0.0f}), matches({5.0f}, {-0.0f}));
  EXPECT_EQ(zeros.identical_entries, 0);
  const StereoAgreement nans = compare_stereo_matches(matches({nan}, {1.0f}), matches({nan}, {1.0f}));
  EXPECT_EQ(nans.identical_entries, 1);
}

TEST(CompareStereoMatches, MissingEntriesAreNeverIdentical) {
  StereoMatches shorter = sample();
  shorter.u_right.resize(3);
  shorter.depth.resize(3);
  const StereoAgreement a = compare_stereo_matches(sample(), shorter);
  EXPECT_EQ(a.reference_count, 5);
  EXPECT_EQ(a.candidate_count, 3);
  EXPECT_EQ(a.compared, 5);
  EXPECT_EQ(a.identical_entries, 3);
  EXPECT_EQ(a.reference_matched, 3);
  EXPECT_EQ(a.candidate_matched, 2);
  EXPECT_EQ(a.both_matched, 2);
  ASSERT_EQ(a.mismatches.size(), 2u);
  EXPECT_EQ(a.mismatches[0].index, 3);
  EXPECT_TRUE(a.mismatches[0].reference.has_value());
  EXPECT_FALSE(a.mismatches[0].candidate.has_value());
  EXPECT_FALSE(a.identical());

  const StereoAgreement reversed = compare_stereo_matches(shorter, sample());
  EXPECT_EQ(reversed.compared, 5);
  EXPECT_FALSE(reversed.mismatches.at(1).reference.has_value());
  EXPECT_EQ(reversed.mismatches.at(1).candidate->u_right, 7.0f);
}

TEST(CompareStereoMatches, KeepsOnlyTheFirstMismatches) {
  StereoMatches candidate = sample();
  for (float& u : candidate.u_right) u += 1.0f;
  const StereoAgreement a = compare_stereo_matches(sample(), candidate, 2);
  EXPECT_EQ(a.mismatch_count, 5);
  ASSERT_EQ(a.mismatches.size(), 2u);
  EXPECT_EQ(a.mismatches[1].index, 1);
  EXPECT_EQ(compare_stereo_matches(sample(), candidate, 0).mismatches.size(), 0u);
}

TEST(CompareStereoMatches, RejectsMalformedInput) {
  EXPECT_THROW(compare_stereo_matches(matches({1.0f, 2.0f}, {1.0f}), sample()), std::invalid_argument);
  EXPECT_THROW(compare_stereo_matches(sample(), matches({1.0f}, {})), std::invalid_argument);
  EXPECT_THROW(compare_stereo_matches(sample(), sample(), -1), std::invalid_argument);
}

TEST(StereoAgreementTotals, AddsCountsAndWeighsPairsBySize) {
  StereoMatches changed = sample();
  changed.u_right[4] = 8.0f;
  StereoMatches small = matches({1.0f}, {2.0f});

  StereoAgreementTotals totals(1);
  totals.add("cam0/1", compare_stereo_matches(sample(), changed));
  totals.add("cam0/2", compare_stereo_matches(small, small));
  totals.add("cam0/3", compare_stereo_matches(sample(), changed));
  totals.skip("cam0/4", "the candidate could not match it");

  const StereoAgreement& t = totals.total();
  EXPECT_EQ(t.compared, 11);
  EXPECT_EQ(t.reference_count, 11);
  EXPECT_EQ(t.identical_entries, 9);
  EXPECT_EQ(t.reference_matched, 7);
  EXPECT_EQ(t.both_matched, 7);
  EXPECT_EQ(t.mismatch_count, 2);
  EXPECT_DOUBLE_EQ(t.identical_rate(), 9.0 / 11.0);  // not the mean of the pair rates
  EXPECT_FALSE(t.identical());
  ASSERT_EQ(t.mismatches.size(), 1u);  // capped at 1
  EXPECT_EQ(t.mismatches[0].frame, "cam0/1");
  EXPECT_EQ(t.mismatches[0].index, 4);

  ASSERT_EQ(totals.pairs().size(), 3u);
  EXPECT_EQ(totals.pairs()[1].name, "cam0/2");
  EXPECT_TRUE(totals.pairs()[1].agreement.identical());
  EXPECT_EQ(totals.pairs()[2].agreement.mismatches.at(0).frame, "cam0/3");
  ASSERT_EQ(totals.skipped().size(), 1u);
  EXPECT_EQ(totals.skipped()[0].name, "cam0/4");
}

TEST(StereoAgreementTotals, EmptyTotalsAgree) {
  const StereoAgreementTotals totals;
  EXPECT_EQ(totals.total().compared, 0);
  EXPECT_TRUE(totals.total().identical());
  EXPECT_TRUE(totals.pairs().empty());
}

}  // namespace
}  // namespace orbgpu
