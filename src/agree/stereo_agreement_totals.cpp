// StereoAgreementTotals: stereo match agreement summed over the pairs of a sequence.
#include "orbgpu/stereo_agreement.hpp"

namespace orbgpu {

StereoAgreementTotals::StereoAgreementTotals(int max_total_mismatches)
    : max_total_mismatches_(max_total_mismatches) {}

void StereoAgreementTotals::add(const std::string& pair_name, const StereoAgreement& pair) {
  StereoPairRecord record{pair_name, pair};
  for (StereoMismatch& m : record.agreement.mismatches) m.frame = pair_name;

  StereoAgreement& t = total_;
  t.reference_count += pair.reference_count;
  t.candidate_count += pair.candidate_count;
  t.compared += pair.compared;
  t.identical_entries += pair.identical_entries;
  t.reference_matched += pair.reference_matched;
  t.candidate_matched += pair.candidate_matched;
  t.both_matched += pair.both_matched;
  t.mismatch_count += pair.mismatch_count;
  for (const StereoMismatch& m : record.agreement.mismatches) {
    if (static_cast<int>(t.mismatches.size()) >= max_total_mismatches_) break;
    t.mismatches.push_back(m);
  }
  pairs_.push_back(std::move(record));
}

void StereoAgreementTotals::skip(const std::string& pair_name, const std::string& reason) {
  skipped_.push_back({pair_name, reason});
}

}  // namespace orbgpu
