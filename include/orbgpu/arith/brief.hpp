#pragma once
// Steered BRIEF: 256 intensity comparisons on the blurred level image, the test pattern
// rotated by the keypoint angle (algorithm 3.9).
#include <cstdint>

#include "orbgpu/arith/hd.hpp"

namespace orbgpu::arith {

inline constexpr int kDescriptorBytes = 32;

// How the reference build evaluated the rotated offsets x*sin + y*cos and x*cos - y*sin.
enum class OffsetRounding : std::uint8_t {
  Separate,  // every product and sum rounded (ORB-SLAM3 built with -ffp-contract=off / no FMA)
  Fused,     // GCC -O3 -march=native on an FMA CPU: the x term fused into the add/sub
};

// Degrees to radians exactly as ORB-SLAM3: angle * (float)(pi / 180).
ORBGPU_HD inline float degrees_to_radians(float angle) {
  return fmul(angle, bits_to_float(0x3c8efa35u));
}

struct RotatedOffset {
  int row, col;
};

ORBGPU_HD inline RotatedOffset rotate_offset(int px, int py, float cos_a, float sin_a,
                                             OffsetRounding rounding) {
  const float x = static_cast<float>(px), y = static_cast<float>(py);
  float row, col;
  if (rounding == OffsetRounding::Fused) {
    row = ffma(x, sin_a, fmul(y, cos_a));
    col = ffma(x, cos_a, -fmul(y, sin_a));
  } else {
    row = fadd(fmul(x, sin_a), fmul(y, cos_a));
    col = fsub(fmul(x, cos_a), fmul(y, sin_a));
  }
  return RotatedOffset{round_even(row), round_even(col)};
}

// centre points at the keypoint's pixel of the blurred image; pattern holds 256 pairs as
// (x1, y1, x2, y2). Bit k of byte i is 1 iff sample(pair 8i+k, first) < sample(..., second).
ORBGPU_HD inline void brief_descriptor(const std::uint8_t* centre, int pitch, float cos_a,
                                       float sin_a, const std::int8_t* pattern,
                                       OffsetRounding rounding, std::uint8_t* out) {
  for (int i = 0; i < kDescriptorBytes; ++i) {
    int value = 0;
    for (int k = 0; k < 8; ++k) {
      const std::int8_t* p = pattern + 4 * (8 * i + k);
      const RotatedOffset a = rotate_offset(p[0], p[1], cos_a, sin_a, rounding);
      const RotatedOffset b = rotate_offset(p[2], p[3], cos_a, sin_a, rounding);
      const int va = centre[a.row * pitch + a.col];
      const int vb = centre[b.row * pitch + b.col];
      value |= (va < vb ? 1 : 0) << k;
    }
    out[i] = static_cast<std::uint8_t>(value);
  }
}

}  // namespace orbgpu::arith
