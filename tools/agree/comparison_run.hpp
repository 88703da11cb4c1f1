#pragma once
// The loop of orbgpu-agree: read each frame, get both sides' features, compare them.
#include <optional>
#include <string>

#include <opencv2/core.hpp>

#include "agree_options.hpp"
#include "feature_side.hpp"
#include "frame_source.hpp"
#include "orbgpu/agreement.hpp"

namespace orbgpu::agree {

// The frame the overlay figure shows: the least exact one, or the first when all agree.
struct OverlayFrame {
  std::string name;
  cv::Mat gray;
  Features reference;
  Features candidate;
  double identical_row_rate = 1.0;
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
};

ComparisonRun run_comparison(FrameSource& source, FeatureSide& reference, FeatureSide& candidate,
                             const AgreeOptions& options);

}  // namespace orbgpu::agree
