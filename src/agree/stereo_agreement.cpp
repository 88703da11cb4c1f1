// compare_stereo_matches and the derived figures of StereoAgreement.
#include <algorithm>
#include <cstring>
#include <stdexcept>

#include "orbgpu/stereo_agreement.hpp"

namespace orbgpu {
namespace {

bool same_bits(float a, float b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// The entries of one side, checked to be u_right/depth pairs.
int entry_count(const StereoMatches& matches, const char* side) {
  if (matches.u_right.size() != matches.depth.size())
    throw std::invalid_argument(std::string("compare_stereo_matches: the ") + side + " side has " +
                                std::to_string(matches.u_right.size()) + " u_right but " +
                                std::to_string(matches.depth.size()) + " depth values");
  return static_cast<int>(matches.u_right.size());
}

std::optional<StereoEntry> entry(const StereoMatches& matches, int index) {
  if (index >= static_cast<int>(matches.u_right.size())) return std::nullopt;
  return StereoEntry{matches.u_right[index], matches.depth[index]};
}

bool is_matched(const std::optional<StereoEntry>& e) { return e && e->u_right != -1.0f; }

}  // namespace

double StereoAgreement::identical_rate() const {
  return compared == 0 ? 1.0 : static_cast<double>(identical_entries) / static_cast<double>(compared);
}

bool StereoAgreement::identical() const {
  return reference_count == candidate_count && identical_entries == compared;
}

StereoAgreement compare_stereo_matches(const StereoMatches& reference, const StereoMatches& candidate,
                                       int max_mismatches) {
  if (max_mismatches < 0)
    throw std::invalid_argument("compare_stereo_matches: max_mismatches must be >= 0, got " +
                                std::to_string(max_mismatches));
  StereoAgreement a;
  a.reference_count = entry_count(reference, "reference");
  a.candidate_count = entry_count(candidate, "candidate");
  a.compared = std::max(a.reference_count, a.candidate_count);
  for (int i = 0; i < a.compared; ++i) {
    const std::optional<StereoEntry> r = entry(reference, i);
    const std::optional<StereoEntry> c = entry(candidate, i);
    const bool r_matched = is_matched(r), c_matched = is_matched(c);
    a.reference_matched += r_matched;
    a.candidate_matched += c_matched;
    a.both_matched += r_matched && c_matched;
    if (r && c && same_bits(r->u_right, c->u_right) && same_bits(r->depth, c->depth)) {
      ++a.identical_entries;
      continue;
    }
    ++a.mismatch_count;
    if (static_cast<int>(a.mismatches.size()) < max_mismatches) a.mismatches.push_back({"", i, r, c});
  }
  return a;
}

}  // namespace orbgpu
