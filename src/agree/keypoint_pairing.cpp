#include <cstdint>
#include <cstring>
#include <map>
#include <tuple>
#include <vector>

#include "orbgpu/agreement.hpp"

namespace orbgpu {
namespace {

std::uint32_t bits_of(float value) {
  std::uint32_t bits;
  std::memcpy(&bits, &value, sizeof bits);
  return bits;
}

using PositionKey = std::tuple<std::uint32_t, std::uint32_t, int>;

PositionKey position_key(const cv::KeyPoint& k) { return {bits_of(k.pt.x), bits_of(k.pt.y), k.octave}; }

}  // namespace

KeypointPairing pair_by_position(const Features& reference, const Features& candidate) {
  const std::vector<cv::KeyPoint>& ref = reference.keypoints;
  const std::vector<cv::KeyPoint>& cand = candidate.keypoints;
  KeypointPairing pairing;
  pairing.candidate_of_reference.assign(ref.size(), -1);
  pairing.reference_of_candidate.assign(cand.size(), -1);

  // Candidate indices per position, in output order; duplicates are consumed front to back.
  std::map<PositionKey, std::vector<int>> candidates_at;
  for (int i = static_cast<int>(cand.size()) - 1; i >= 0; --i)
    candidates_at[position_key(cand[static_cast<size_t>(i)])].push_back(i);
  for (size_t r = 0; r < ref.size(); ++r) {
    const auto found = candidates_at.find(position_key(ref[r]));
    if (found == candidates_at.end() || found->second.empty()) continue;
    const int c = found->second.back();
    found->second.pop_back();
    pairing.candidate_of_reference[r] = c;
    pairing.reference_of_candidate[static_cast<size_t>(c)] = static_cast<int>(r);
  }
  return pairing;
}

}  // namespace orbgpu
