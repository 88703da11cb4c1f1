#pragma once
// Constructed Features for the comparison tests.
#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include "orbgpu/features.hpp"

namespace orbgpu::test {

// n keypoints on a grid, octave i % levels, with distinct pseudo-random descriptors.
inline Features make_features(int n, int levels = 4, std::uint32_t seed = 1) {
  Features f;
  f.descriptors = cv::Mat(n, 32, CV_8U);
  std::uint32_t state = seed;
  for (int i = 0; i < n; ++i) {
    const int octave = i % levels;
    const float scale = static_cast<float>(1 << octave);
    cv::KeyPoint k(cv::Point2f(10.0f + 3.5f * static_cast<float>(i % 50), 20.0f + 2.25f * static_cast<float>(i / 50)),
                   31.0f * scale, 0.5f * static_cast<float>(i), 1e-4f * static_cast<float>(i + 1), octave);
    f.keypoints.push_back(k);
    for (int b = 0; b < 32; ++b) {
      state = state * 1664525u + 1013904223u;
      f.descriptors.at<std::uint8_t>(i, b) = static_cast<std::uint8_t>(state >> 24);
    }
  }
  f.mono_count = n;
  return f;
}

inline Features copy_of(const Features& f) {
  Features c = f;
  c.descriptors = f.descriptors.clone();
  return c;
}

}  // namespace orbgpu::test
