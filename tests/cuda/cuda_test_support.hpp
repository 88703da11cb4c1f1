#pragma once
// Helpers shared by the GPU tests.
#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "orbgpu/dump.hpp"
#include "orbgpu/extractor.hpp"

#define ORBGPU_REQUIRE_GPU()                                                   \
  do {                                                                         \
    if (!::orbgpu::cuda_available()) GTEST_SKIP() << "no CUDA device present"; \
  } while (0)

namespace orbgpu::test {

// A textured random image (blurred noise plus blocks), reproducible from the seed.
inline cv::Mat textured_image(int w, int h, int seed) {
  cv::Mat m(h, w, CV_8UC1);
  cv::RNG rng(seed);
  rng.fill(m, cv::RNG::UNIFORM, 0, 256);
  cv::Mat out;
  cv::GaussianBlur(m, out, cv::Size(3, 3), 0.5 + (seed % 5) * 0.3);
  const int blocks = 5 + seed % 20;
  for (int b = 0; b < blocks; ++b) {
    const int x = rng.uniform(0, w), y = rng.uniform(0, h);
    cv::rectangle(out, cv::Rect(x, y, rng.uniform(3, 60), rng.uniform(3, 60)),
                  cv::Scalar(rng.uniform(0, 256)), cv::FILLED);
  }
  return out;
}

inline std::string dump_of(const Features& f, cv::Size s) { return format_dump(f, s); }

}  // namespace orbgpu::test
