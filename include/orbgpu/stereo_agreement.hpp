#pragma once
// Agreement between two stereo matching results of the same pair (StereoFeatures::matches): how
// far a candidate (e.g. the Cuda backend) is from a reference (e.g. the Reference backend).
//
//   const orbgpu::StereoAgreement s = orbgpu::compare_stereo_matches(reference.matches, candidate.matches);
//   s.identical_rate();   // the share of left keypoints whose u_right and depth are bitwise equal
//
// Entry i of both sides belongs to left keypoint i. It is identical when its u_right and its depth
// have the same bit patterns on both sides; an entry one side lacks (the two lengths differ) is
// never identical. An entry is matched when its u_right is not -1 (the golden-stereo dump's rule).
// Rates divide by the larger of the two lengths (`compared`); two empty results agree 100%.
// Totals over many pairs add the counts first (they weigh pairs by their keypoint count).
#include <optional>
#include <string>
#include <vector>

#include "orbgpu/features.hpp"

namespace orbgpu {

// One side's entry of a left keypoint.
struct StereoEntry {
  float u_right = -1.0f;
  float depth = -1.0f;
};

// A left keypoint whose entries differ.
struct StereoMismatch {
  std::string frame;  // set by StereoAgreementTotals, empty for a single comparison
  int index = -1;     // the left keypoint
  std::optional<StereoEntry> reference;  // empty where that side has no entry `index`
  std::optional<StereoEntry> candidate;
};

struct StereoAgreement {
  int reference_count = 0;   // entries (left keypoints) of each side
  int candidate_count = 0;
  int compared = 0;          // the larger of the two counts (summed per pair in totals)
  int identical_entries = 0; // u_right and depth bitwise equal
  int reference_matched = 0; // entries with u_right != -1
  int candidate_matched = 0;
  int both_matched = 0;      // entries matched on both sides (equal or not)
  int mismatch_count = 0;    // compared - identical_entries, of which the first few are kept
  std::vector<StereoMismatch> mismatches;

  // identical_entries / compared; 1 when there is nothing to compare.
  double identical_rate() const;
  // Both results equal in every bit, their lengths included.
  bool identical() const;
};

// Throws std::invalid_argument when a side's u_right and depth differ in length, or for a
// negative `max_mismatches` (how many StereoMismatch records to keep).
StereoAgreement compare_stereo_matches(const StereoMatches& reference, const StereoMatches& candidate,
                                       int max_mismatches = 20);

struct StereoPairRecord {
  std::string name;
  StereoAgreement agreement;
};

struct SkippedStereoPair {
  std::string name;
  std::string reason;
};

// Totals and per-pair records over a sequence.
class StereoAgreementTotals {
 public:
  explicit StereoAgreementTotals(int max_total_mismatches = 20);

  void add(const std::string& pair_name, const StereoAgreement& pair);
  void skip(const std::string& pair_name, const std::string& reason);

  const StereoAgreement& total() const { return total_; }
  const std::vector<StereoPairRecord>& pairs() const { return pairs_; }
  const std::vector<SkippedStereoPair>& skipped() const { return skipped_; }

 private:
  int max_total_mismatches_;
  StereoAgreement total_;
  std::vector<StereoPairRecord> pairs_;
  std::vector<SkippedStereoPair> skipped_;
};

}  // namespace orbgpu
