#include <algorithm>

#include "orbgpu/agreement.hpp"

namespace orbgpu {
namespace {

void add_octave(OctaveAgreement& into, const OctaveAgreement& o) {
  into.reference_count += o.reference_count;
  into.candidate_count += o.candidate_count;
  into.exact_matched += o.exact_matched;
  into.position_matched += o.position_matched;
  into.identical_descriptors += o.identical_descriptors;
  into.equal_bits += o.equal_bits;
}

}  // namespace

AgreementAccumulator::AgreementAccumulator(int max_total_mismatches)
    : max_total_mismatches_(max_total_mismatches) {}

void AgreementAccumulator::add(const std::string& frame_name, const FrameAgreement& frame) {
  FrameRecord record{frame_name, frame};
  for (KeypointMismatch& m : record.agreement.mismatches) m.frame = frame_name;

  FrameAgreement& t = total_;
  t.reference_count += frame.reference_count;
  t.candidate_count += frame.candidate_count;
  t.rows += frame.rows;
  t.reference_mono_count += frame.reference_mono_count;
  t.candidate_mono_count += frame.candidate_mono_count;
  t.exact_same_index += frame.exact_same_index;
  t.identical_rows += frame.identical_rows;
  t.exact_matched += frame.exact_matched;
  t.position_matched += frame.position_matched;
  t.identical_descriptors += frame.identical_descriptors;
  t.equal_bits += frame.equal_bits;
  for (size_t d = 0; d < t.hamming_histogram.size(); ++d) t.hamming_histogram[d] += frame.hamming_histogram[d];
  if (t.per_octave.size() < frame.per_octave.size()) t.per_octave.resize(frame.per_octave.size());
  for (size_t o = 0; o < frame.per_octave.size(); ++o) add_octave(t.per_octave[o], frame.per_octave[o]);
  t.mismatch_count += frame.mismatch_count;
  for (const KeypointMismatch& m : record.agreement.mismatches) {
    if (static_cast<int>(t.mismatches.size()) >= max_total_mismatches_) break;
    t.mismatches.push_back(m);
  }
  frames_.push_back(std::move(record));
}

void AgreementAccumulator::skip(const std::string& frame_name, const std::string& reason) {
  skipped_.push_back({frame_name, reason});
}

}  // namespace orbgpu
