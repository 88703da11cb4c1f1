#pragma once
// Helpers shared by the GPU tests.
#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "orbgpu/dump.hpp"
#include "orbgpu/extractor.hpp"
#include "support/synthetic_images.hpp"

#define ORBGPU_REQUIRE_GPU()                                                   \
  do {                                                                         \
    if (!::orbgpu::cuda_available()) GTEST_SKIP() << "no CUDA device present"; \
  } while (0)

namespace orbgpu::test {

inline std::string dump_of(const Features& f, cv::Size s) { return format_dump(f, s); }

}  // namespace orbgpu::test
