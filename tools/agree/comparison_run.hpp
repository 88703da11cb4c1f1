#pragma once
// The loop of orbgpu-agree: read each frame, get both sides' features, compare them.
#include <optional>
#include <string>

#include <opencv2/core.hpp>

#include "agree_options.hpp"
#include "feature_side.hpp"
#include "frame_source.hpp"
#include "orbgpu/agreement.hpp"
#include "orbgpu/stereo_agreement.hpp"
#include "stereo_setup.hpp"

namespace orbgpu::agree {

// The frame the overlay figure shows: the least exact one, or the first when all agree.
struct OverlayFrame {
  std::string name;
  cv::Mat gray;
  Features reference;
  Features candidate;
  double identical_row_rate = 1.0;
};

// The stereo matches of the run's pairs, when both sides matched them.
struct StereoComparison {
  StereoCalibration calibration;
  std::string calibration_source;
  StereoAgreementTotals totals;
};

struct ComparisonRun {
  std::string source_description;
  std::string source_kind;
  std::string reference_label;
  std::string candidate_label;
  AgreementAccumulator accumulator;
  std::optional<OverlayFrame> overlay;
  std::optional<std::string> size_warning;  // frames that differ from --settings' image size
  // Wall-clock seconds each side spent on all frames (a dump side: reading and parsing).
  double reference_seconds = 0, candidate_seconds = 0;
  std::size_t timed_frames = 0;
  std::optional<StereoComparison> stereo;  // set when stereo matches are compared
  std::string stereo_not_compared;         // StereoSetup::not_compared, for the reports
};

// `stereo` is what both sides were made with (resolve_stereo_setup).
ComparisonRun run_comparison(FrameSource& source, FeatureSide& reference, FeatureSide& candidate,
                             const AgreeOptions& options, const StereoSetup& stereo = {});

// Exact agreement (identical rows) and, where stereo matches are compared, their identity rate
// both at least `percent`.
bool meets_requirement(const ComparisonRun& run, double percent);
// Keypoints, descriptors and any compared stereo matches bit-identical.
bool all_identical(const ComparisonRun& run);

}  // namespace orbgpu::agree
