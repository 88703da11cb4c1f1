#pragma once
// One side of the comparison: a backend that extracts the frames, or a folder of dumps.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "agree_options.hpp"
#include "frame_source.hpp"
#include "orbgpu/features.hpp"

namespace orbgpu::agree {

// The features of one image, or why there are none.
struct SideResult {
  std::optional<Features> features;
  std::string problem;
};

class FeatureSide {
 public:
  virtual ~FeatureSide() = default;
  // "cuda", "reference" or "dumps in '<dir>'".
  virtual std::string label() const = 0;
  // One result per image of `frame`, in order; images with a problem get none.
  virtual std::vector<SideResult> features(const InputFrame& frame) = 0;
};

// Throws ToolError (usage) when the backend cannot start.
std::unique_ptr<FeatureSide> make_backend_side(Backend backend, const ExtractorConfig& config, LappingArea lapping);
// Throws ToolError (usage) when `dir` is not a folder.
std::unique_ptr<FeatureSide> make_dump_side(const std::string& dir);

}  // namespace orbgpu::agree
