#pragma once
// Where the time of one Extractor::extract_stereo call went, in milliseconds of the host's
// steady clock:
//
//   orbgpu::ExtractionTimes times;
//   orbgpu::StereoFeatures f = ex.extract_stereo(left, right, calibration, times);
//   if (times.stereo_matching_ms) ...  // the parts are set where the backend can time them
//
// The Reference and Portable backends run the stages one after another on the host and time
// each. The Cuda backend extracts both images and matches them in one device submission, so
// it reports the total only and leaves the parts unset (they do not exist apart).
#include <optional>

namespace orbgpu {

struct ExtractionTimes {
  double total_ms = 0;  // the whole call: input checks, both extractions, matching, copies
  std::optional<double> left_ms;             // the left image's extraction
  std::optional<double> right_ms;            // the right image's extraction (it runs first)
  std::optional<double> stereo_matching_ms;  // only calls with a calibration match
};

}  // namespace orbgpu
