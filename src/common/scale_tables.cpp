#include "orbgpu/scale_tables.hpp"

#include <algorithm>
#include <cmath>

#include "orbgpu/arith/hd.hpp"

namespace orbgpu {

ScaleTables ScaleTables::compute(const ExtractorConfig& config) {
  config.validate();
  const int n = config.nlevels;
  // ORB-SLAM3 stores the float setting in a double member.
  const double scale = static_cast<double>(config.scale_factor);
  ScaleTables t;
  t.scale_factors.resize(n);
  t.inv_scale_factors.resize(n);
  t.sigma2.resize(n);
  t.inv_sigma2.resize(n);
  t.features_per_level.resize(n);
  t.patch_sizes.resize(n);
  t.scale_factors[0] = 1.f;
  for (int l = 1; l < n; ++l)
    t.scale_factors[l] = static_cast<float>(static_cast<double>(t.scale_factors[l - 1]) * scale);
  for (int l = 0; l < n; ++l) {
    t.sigma2[l] = t.scale_factors[l] * t.scale_factors[l];
    t.inv_scale_factors[l] = 1.f / t.scale_factors[l];
    t.inv_sigma2[l] = 1.f / t.sigma2[l];
    t.patch_sizes[l] = static_cast<int>(31.f * t.scale_factors[l]);
  }
  const float factor = static_cast<float>(1.0 / scale);
  const float q = static_cast<float>(std::pow(static_cast<double>(factor), static_cast<double>(n)));
  float desired = static_cast<float>(config.nfeatures) * (1.f - factor) / (1.f - q);
  int sum = 0;
  for (int l = 0; l < n - 1; ++l) {
    t.features_per_level[l] = arith::round_even(desired);
    sum += t.features_per_level[l];
    desired *= factor;
  }
  t.features_per_level[n - 1] = std::max(config.nfeatures - sum, 0);
  return t;
}

cv::Size ScaleTables::level_size(cv::Size input, int level) const {
  const float inv = inv_scale_factors.at(level);
  return {arith::round_even(static_cast<float>(input.width) * inv),
          arith::round_even(static_cast<float>(input.height) * inv)};
}

}  // namespace orbgpu
