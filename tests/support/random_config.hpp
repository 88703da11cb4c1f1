#pragma once
// Random extractor settings over the whole accepted range, for the backend comparisons.
#include <random>

#include "orbgpu/extractor_config.hpp"

namespace orbgpu::test {

// The i-th of a series: every `area_every`-th has scale factor 2 (the 2x area-average resize
// path), every third the fused descriptor rounding.
inline ExtractorConfig random_config(std::mt19937& rng, int i, int area_every) {
  ExtractorConfig c;
  c.nfeatures = std::uniform_int_distribution<int>(1, 5000)(rng);
  c.scale_factor = std::uniform_real_distribution<float>(1.05f, 2.0f)(rng);
  if (i % area_every == 0) c.scale_factor = 2.0f;
  c.nlevels = std::uniform_int_distribution<int>(1, 12)(rng);
  c.ini_th_fast = std::uniform_int_distribution<int>(0, 60)(rng);
  c.min_th_fast = std::uniform_int_distribution<int>(0, 30)(rng);
  c.rounding = i % 3 == 0 ? DescriptorRounding::Fused : DescriptorRounding::Separate;
  return c;
}

}  // namespace orbgpu::test
