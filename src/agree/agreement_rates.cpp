// The derived figures of OctaveAgreement and FrameAgreement.
#include <algorithm>

#include "orbgpu/agreement.hpp"

namespace orbgpu {
namespace {

// An empty population agrees fully: nothing differs.
double share(std::int64_t part, std::int64_t whole) {
  return whole == 0 ? 1.0 : static_cast<double>(part) / static_cast<double>(whole);
}

constexpr std::int64_t kBits = FrameAgreement::kDescriptorBits;

}  // namespace

double OctaveAgreement::exact_matched_rate() const {
  return share(exact_matched, std::max(reference_count, candidate_count));
}
double OctaveAgreement::position_rate() const {
  return share(position_matched, std::max(reference_count, candidate_count));
}
double OctaveAgreement::bit_agreement() const { return share(equal_bits, kBits * position_matched); }
double OctaveAgreement::identical_descriptor_rate() const {
  return share(identical_descriptors, position_matched);
}

double FrameAgreement::exact_same_index_rate() const { return share(exact_same_index, rows); }
double FrameAgreement::identical_row_rate() const { return share(identical_rows, rows); }
double FrameAgreement::exact_matched_rate() const { return share(exact_matched, rows); }
double FrameAgreement::position_rate() const { return share(position_matched, rows); }
double FrameAgreement::bit_agreement() const { return share(equal_bits, kBits * position_matched); }
double FrameAgreement::identical_descriptor_rate() const {
  return share(identical_descriptors, position_matched);
}

bool FrameAgreement::identical() const {
  return reference_count == candidate_count && identical_rows == rows &&
         reference_mono_count == candidate_mono_count;
}

std::string to_string(MismatchKind kind) {
  switch (kind) {
    case MismatchKind::Missing: return "missing";
    case MismatchKind::Extra: return "extra";
    case MismatchKind::AttributesDiffer: return "attributes";
    case MismatchKind::DescriptorDiffers: return "descriptor";
    case MismatchKind::IndexDiffers: return "index";
  }
  return "unknown";
}

}  // namespace orbgpu
