#pragma once
// Texts of the stereo match comparison shared by the summary table and report.md.
#include <optional>
#include <string>

#include "comparison_run.hpp"
#include "orbgpu/stereo_agreement.hpp"

namespace orbgpu::agree {

// "2000 of 2000 left keypoints identical (100.000%), 812 matched" (or "812 / 815 matched
// (reference / candidate)" where the sides differ).
std::string stereo_figures_text(const StereoAgreement& total);
// "fx 435.2, bf 47.9063873 (from cam0/cam1 sensor.yaml of 'seq')".
std::string stereo_calibration_text(const StereoComparison& stereo);
// "u_right 100.5, depth 3.2" or "-" for an absent entry.
std::string stereo_entry_text(const std::optional<StereoEntry>& entry);

}  // namespace orbgpu::agree
