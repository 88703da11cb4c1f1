#include "stereo_text.hpp"

#include <cstdio>

#include "percent_text.hpp"

namespace orbgpu::agree {
namespace {

std::string float_text(float value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.9g", value);
  return text;
}

}  // namespace

std::string stereo_figures_text(const StereoAgreement& t) {
  std::string text = std::to_string(t.identical_entries) + " of " + std::to_string(t.compared) +
                     " left keypoints identical (" + percent_text(t.identical_rate()) + "), ";
  if (t.reference_matched == t.candidate_matched) return text + std::to_string(t.reference_matched) + " matched";
  return text + std::to_string(t.reference_matched) + " / " + std::to_string(t.candidate_matched) +
         " matched (reference / candidate)";
}

std::string stereo_calibration_text(const StereoComparison& stereo) {
  return "fx " + float_text(stereo.calibration.fx) + ", bf " + float_text(stereo.calibration.bf) + " (from " +
         stereo.calibration_source + ")";
}

std::string stereo_entry_text(const std::optional<StereoEntry>& entry) {
  if (!entry) return "-";
  return "u_right " + float_text(entry->u_right) + ", depth " + float_text(entry->depth);
}

}  // namespace orbgpu::agree
