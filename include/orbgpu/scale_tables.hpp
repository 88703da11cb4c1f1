#pragma once
// The scale pyramid's parameters exactly as ORB-SLAM3 computes them (algorithm 3.1, 3.2.1).
#include <vector>

#include <opencv2/core.hpp>

#include "orbgpu/extractor_config.hpp"

namespace orbgpu {

struct ScaleTables {
  std::vector<float> scale_factors;          // s[l]: iterated float product of scale_factor
  std::vector<float> inv_scale_factors;      // 1 / s[l]
  std::vector<float> sigma2;                 // s[l]^2
  std::vector<float> inv_sigma2;             // 1 / s[l]^2
  std::vector<int> features_per_level;       // the quadtree's target N[l]
  std::vector<int> patch_sizes;              // keypoint size per level: trunc(31 * s[l])

  static ScaleTables compute(const ExtractorConfig& config);

  int levels() const { return static_cast<int>(scale_factors.size()); }
  // Size of level l for an input of `input` pixels: rne(W0 * inv[l]), rne(H0 * inv[l]).
  cv::Size level_size(cv::Size input, int level) const;
};

}  // namespace orbgpu
