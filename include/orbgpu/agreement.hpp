#pragma once
// Agreement between two extraction results: how far a candidate (e.g. the Cuda backend) is
// from a reference (e.g. the Reference backend or a dump of ORB-SLAM3 itself).
//
//   const orbgpu::FrameAgreement f = orbgpu::compare_features(reference, candidate);
//   f.exact_keypoints_matched_rate();   // the "exact keypoints" figure of the literature
//
// Figures, all bitwise (floats compared by their bit patterns):
//  - exact keypoint, same index: output row i of both sides has equal x, y, octave, angle,
//    response and size. Sensitive to output order.
//  - exact keypoint, set-matched: keypoints are paired by (x, y, octave) regardless of their
//    index; a pair counts when angle, response and size are equal too. Insensitive to order.
//  - position: the pairs by (x, y, octave).
//  - descriptors, over the position pairs: the share of the 256 bits that are equal, the share
//    of identical descriptors and the histogram of Hamming distances.
//  - identical rows: row i of both sides equal in all six attributes and in the descriptor;
//    100% exactly when the outputs are bit-identical (the strictest figure).
// Keypoint rates divide by the larger of the two keypoint counts (`rows`), so both missing and extra
// keypoints lower them; two empty results agree 100%. Descriptor rates divide by the number of
// position pairs. Totals over many frames add the counts first (they weigh frames by size).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "orbgpu/features.hpp"

namespace orbgpu {

// For each keypoint of one side, the index of its (x, y, octave) partner on the other, or -1.
// Duplicates of one position are paired in output order.
struct KeypointPairing {
  std::vector<int> candidate_of_reference;
  std::vector<int> reference_of_candidate;
};
KeypointPairing pair_by_position(const Features& reference, const Features& candidate);

enum class MismatchKind {
  Missing,            // a reference keypoint without a position partner
  Extra,              // a candidate keypoint without a position partner
  AttributesDiffer,   // position partners whose angle, response or size differ
  DescriptorDiffers,  // exact partners whose descriptors differ
  IndexDiffers,       // identical partners at different output indices
};
std::string to_string(MismatchKind kind);

struct KeypointMismatch {
  MismatchKind kind = MismatchKind::Missing;
  std::string frame;        // set by AgreementAccumulator, empty for a single comparison
  int reference_index = -1; // -1 for Extra
  int candidate_index = -1; // -1 for Missing
  cv::KeyPoint reference;   // valid when reference_index >= 0
  cv::KeyPoint candidate;   // valid when candidate_index >= 0
  int hamming = -1;         // descriptor distance of position partners, else -1
};

struct OctaveAgreement {
  int reference_count = 0;
  int candidate_count = 0;
  int exact_matched = 0;     // set-matched exact keypoints (of the reference's octave)
  int position_matched = 0;
  int identical_descriptors = 0;
  std::int64_t equal_bits = 0;

  double exact_matched_rate() const;
  double position_rate() const;
  double bit_agreement() const;
  double identical_descriptor_rate() const;
};

struct FrameAgreement {
  static constexpr int kDescriptorBits = 256;

  int reference_count = 0;
  int candidate_count = 0;
  int rows = 0;                  // the larger of the two counts (summed per frame in totals)
  int reference_mono_count = 0;  // Features::mono_count (summed in totals)
  int candidate_mono_count = 0;
  int exact_same_index = 0;      // rows with equal keypoints at the same index
  int identical_rows = 0;        // rows with equal keypoints and descriptors
  int exact_matched = 0;         // set-matched exact keypoints
  int position_matched = 0;
  int identical_descriptors = 0; // among position pairs
  std::int64_t equal_bits = 0;   // among position pairs
  std::array<std::int64_t, kDescriptorBits + 1> hamming_histogram{};  // of position pairs
  std::vector<OctaveAgreement> per_octave;  // indexed by octave; as many as either side uses
  int mismatch_count = 0;                   // all mismatches, of which the first few are kept
  std::vector<KeypointMismatch> mismatches;

  double exact_same_index_rate() const;
  double identical_row_rate() const;
  double exact_matched_rate() const;
  double position_rate() const;
  double bit_agreement() const;              // equal bits / (256 * position pairs)
  double identical_descriptor_rate() const;  // identical descriptors / position pairs
  // Both outputs equal in every bit, order and mono count included.
  bool identical() const;
};

struct CompareOptions {
  int max_mismatches = 20;  // how many KeypointMismatch records to keep
};

// Throws std::invalid_argument when a side's descriptors are not keypoints.size() x 32 CV_8U.
FrameAgreement compare_features(const Features& reference, const Features& candidate,
                                const CompareOptions& options = {});

struct FrameRecord {
  std::string name;
  FrameAgreement agreement;
};

struct SkippedFrame {
  std::string name;
  std::string reason;
};

// Totals and per-frame records over a sequence.
class AgreementAccumulator {
 public:
  explicit AgreementAccumulator(int max_total_mismatches = 20);

  void add(const std::string& frame_name, const FrameAgreement& frame);
  void skip(const std::string& frame_name, const std::string& reason);

  const FrameAgreement& total() const { return total_; }
  const std::vector<FrameRecord>& frames() const { return frames_; }
  const std::vector<SkippedFrame>& skipped() const { return skipped_; }

 private:
  int max_total_mismatches_;
  FrameAgreement total_;
  std::vector<FrameRecord> frames_;
  std::vector<SkippedFrame> skipped_;
};

// The figures the best published GPU port of ORB-SLAM3's extractor reaches, for reports.
struct PublishedAgreement {
  static constexpr double exact_keypoints = 0.947;
  static constexpr double bit_agreement = 0.9990;
  static constexpr double identical_descriptors = 0.788;
};

}  // namespace orbgpu
