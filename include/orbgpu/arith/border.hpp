#pragma once
// Reflect-101 border indexing (OpenCV BORDER_REFLECT_101: "gfedcb|abcdefgh|gfedcba").
#include "orbgpu/arith/hd.hpp"

namespace orbgpu::arith {

// Maps any index onto [0, n). Applied repeatedly, as cv::borderInterpolate does, so it is
// correct even when the overshoot exceeds the image size. n == 1 maps everything to 0.
ORBGPU_HD inline int reflect101(int i, int n) {
  if (n == 1) return 0;
  while (i < 0 || i >= n) i = i < 0 ? -i : 2 * n - 2 - i;
  return i;
}

}  // namespace orbgpu::arith
