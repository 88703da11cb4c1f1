#pragma once
// OpenCV's bit-exact 8-bit GaussianBlur for a 7x7 kernel with sigma 2 and BORDER_REFLECT_101
// (algorithm 3.8): separable Q8 kernel, exact integer sums, one final rounding.
#include <cstdint>

#include "orbgpu/arith/border.hpp"
#include "orbgpu/arith/hd.hpp"

namespace orbgpu::arith {

inline constexpr int kGaussRadius = 3;

ORBGPU_HD inline int gauss_tap(int offset) {  // offset in -3..3
  constexpr int k[7] = {18, 34, 48, 56, 48, 34, 18};
  return k[offset + kGaussRadius];
}

// Horizontal pass at column x of one image row of width w (< 2^16).
ORBGPU_HD inline int gauss_row_sum(const std::uint8_t* row, int x, int w) {
  int s = 0;
  for (int i = -kGaussRadius; i <= kGaussRadius; ++i) s += gauss_tap(i) * row[reflect101(x + i, w)];
  return s;
}

// Vertical pass over seven horizontal sums (rows y-3 .. y+3, already reflected).
ORBGPU_HD inline std::uint8_t gauss_finish(const int* row_sums7) {
  int s = 0;
  for (int j = 0; j < 7; ++j) s += gauss_tap(j - kGaussRadius) * row_sums7[j];
  return static_cast<std::uint8_t>((s + 32768) >> 16);
}

// One blurred pixel straight from the source image (pitch in bytes), for reference checks
// and for kernels that do not stage the row sums.
ORBGPU_HD inline std::uint8_t gauss_pixel(const std::uint8_t* img, int pitch, int w, int h,
                                          int x, int y) {
  int sums[7];
  for (int j = 0; j < 7; ++j) {
    const int yy = reflect101(y + j - kGaussRadius, h);
    sums[j] = gauss_row_sum(img + static_cast<long long>(yy) * pitch, x, w);
  }
  return gauss_finish(sums);
}

}  // namespace orbgpu::arith
