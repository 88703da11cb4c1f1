#pragma once
// Keypoint orientation by intensity centroid over a radius-15 disc (ORB-SLAM3's IC_Angle),
// with OpenCV's fastAtan2 evaluated exactly as its SSE2 build does (algorithm 3.7).
#include <cstdint>

#include "orbgpu/arith/hd.hpp"

namespace orbgpu::arith {

inline constexpr int kHalfPatch = 15;

// Half-width of the circular patch per row offset v = 0..15 (algorithm 3.1; the same for every
// configuration).
ORBGPU_HD inline int patch_umax(int v) {
  constexpr int umax[16] = {15, 15, 15, 15, 14, 14, 14, 13, 13, 12, 11, 10, 9, 8, 6, 3};
  return umax[v];
}

struct Moments {
  int m01, m10;
};

// centre points at the keypoint's pixel; pitch in bytes. Rows below the centre count positive.
ORBGPU_HD inline Moments intensity_moments(const std::uint8_t* centre, int pitch) {
  int m10 = 0, m01 = 0;
  for (int u = -kHalfPatch; u <= kHalfPatch; ++u) m10 += u * centre[u];
  for (int v = 1; v <= kHalfPatch; ++v) {
    const int r = patch_umax(v);
    int row_diff = 0;
    const std::uint8_t* below = centre + v * pitch;
    const std::uint8_t* above = centre - v * pitch;
    for (int u = -r; u <= r; ++u) {
      const int a = below[u], b = above[u];
      row_diff += a - b;
      m10 += u * (a + b);
    }
    m01 += v * row_diff;
  }
  return Moments{m01, m10};
}

// cv::fastAtan2(y, x): degrees in [0, 360), every operation rounded to binary32.
ORBGPU_HD inline float fast_atan2_deg(float y, float x) {
  const float p1 = bits_to_float(0x4265226fu);
  const float p3 = bits_to_float(0xc19556eeu);
  const float p5 = bits_to_float(0x410e9fbfu);
  const float p7 = bits_to_float(0xc0228ad9u);
  const float eps = bits_to_float(0x25800000u);  // (float)DBL_EPSILON
  const float ax = fabsf(x), ay = fabsf(y);
  const bool x_major = ax >= ay;
  const float c = x_major ? fdiv(ay, fadd(ax, eps)) : fdiv(ax, fadd(ay, eps));
  const float c2 = fmul(c, c);
  const float poly =
      fmul(fadd(fmul(fadd(fmul(fadd(fmul(p7, c2), p5), c2), p3), c2), p1), c);
  float a = x_major ? poly : fsub(90.f, poly);
  if (x < 0) a = fsub(180.f, a);
  if (y < 0) a = fsub(360.f, a);
  return a;
}

ORBGPU_HD inline float keypoint_angle(const std::uint8_t* centre, int pitch) {
  const Moments m = intensity_moments(centre, pitch);
  return fast_atan2_deg(static_cast<float>(m.m01), static_cast<float>(m.m10));
}

}  // namespace orbgpu::arith
