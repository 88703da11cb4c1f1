#pragma once
// One side of the comparison: a backend that extracts the frames, or a folder of dumps.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "agree_options.hpp"
#include "frame_source.hpp"
#include "orbgpu/features.hpp"
#include "orbgpu/stereo.hpp"

namespace orbgpu::agree {

// The features of one image, or why there are none.
struct SideResult {
  std::optional<Features> features;
  std::string problem;
};

// The results of one frame: one per image, in order, and for a stereo pair matched by a side
// that matches pairs, the matches of the left keypoints.
struct SideFrame {
  std::vector<SideResult> images;
  std::optional<StereoMatches> matches;
  std::string matches_problem;  // why a side that matches pairs has no matches for this one
};

class FeatureSide {
 public:
  virtual ~FeatureSide() = default;
  // "cuda", "reference" or "dumps in '<dir>'".
  virtual std::string label() const = 0;
  // One result per image of `frame`, in order; images with a problem get none.
  virtual SideFrame features(const InputFrame& frame) = 0;
};

// With `stereo`, stereo pairs go through extract_stereo(left, right, *stereo) and are matched
// (lapping {0, 0}, which the caller checks `lapping` to be equivalent to). Throws ToolError (usage)
// when the backend cannot start.
std::unique_ptr<FeatureSide> make_backend_side(Backend backend, const ExtractorConfig& config, LappingArea lapping,
                                               const std::optional<StereoCalibration>& stereo = std::nullopt);
// Throws ToolError (usage) when `dir` is not a folder.
std::unique_ptr<FeatureSide> make_dump_side(const std::string& dir);

}  // namespace orbgpu::agree
