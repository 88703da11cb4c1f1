#pragma once
// Bilinear 8-bit downscale with OpenCV 4.6's fixed-point arithmetic (cv::resize, INTER_LINEAR),
// algorithm 3.2.2. Coefficients use 11 fractional bits; the vertical pass pre-shifts the row
// sums by 4 and uses a 16-bit multiply-high, which is NOT the same as a single rounding of the
// 2-D sum.
#include <cstdint>

#include "orbgpu/arith/hd.hpp"

namespace orbgpu::arith {

inline constexpr int kResizeOne = 2048;  // 1 << 11

// One destination column's horizontal taps: Hr = S[o0]*w0 + S[o1]*w1.
struct ResizeXTap {
  int o0, o1;
  int w0, w1;
};
// One destination row's vertical taps: rows r0, r1 (already clamped) with weights w0, w1.
struct ResizeYTap {
  int r0, r1;
  int w0, w1;
};

// Source coordinate of destination index d: fl(dbl(dbl((d + 0.5) * scale) - 0.5)).
ORBGPU_HD inline float resize_source_coord(int d, double scale) {
  return static_cast<float>(dsub(dmul(static_cast<double>(d) + 0.5, scale), 0.5));
}

// scale = dbl(1.0 / dbl((double)dst / src)), exactly as OpenCV derives it.
ORBGPU_HD inline double resize_scale(int src_size, int dst_size) {
  const double ratio = static_cast<double>(dst_size) / static_cast<double>(src_size);
  return 1.0 / ratio;
}

// The first destination column whose right tap falls outside the source (OpenCV's xmax).
// Columns from there on use a single tap; sx is non-decreasing in X, so this is a threshold.
ORBGPU_HD inline ResizeXTap resize_x_tap(int X, double scale, int src_w) {
  float fx = resize_source_coord(X, scale);
  int sx = static_cast<int>(floorf(fx));
  fx = fsub(fx, static_cast<float>(sx));
  if (sx < 0) {
    fx = 0.f;
    sx = 0;
  }
  if (sx + 1 >= src_w) {
    // Beyond OpenCV's xmax: the row sum is S[xofs] * 2048 (xofs clamped to the last column).
    if (sx >= src_w - 1) sx = src_w - 1;
    return ResizeXTap{sx, sx, kResizeOne, 0};
  }
  const int w0 = round_even(fmul(fsub(1.f, fx), static_cast<float>(kResizeOne)));
  const int w1 = round_even(fmul(fx, static_cast<float>(kResizeOne)));
  return ResizeXTap{sx, sx + 1, w0, w1};
}

// Vertical coefficients are not clamped (only the row indices are), unlike the horizontal ones.
ORBGPU_HD inline ResizeYTap resize_y_tap(int Y, double scale, int src_h) {
  float fy = resize_source_coord(Y, scale);
  const int sy = static_cast<int>(floorf(fy));
  fy = fsub(fy, static_cast<float>(sy));
  const int w0 = round_even(fmul(fsub(1.f, fy), static_cast<float>(kResizeOne)));
  const int w1 = round_even(fmul(fy, static_cast<float>(kResizeOne)));
  return ResizeYTap{iclamp(sy, 0, src_h - 1), iclamp(sy + 1, 0, src_h - 1), w0, w1};
}

ORBGPU_HD inline int resize_row_sum(const std::uint8_t* src_row, const ResizeXTap& t) {
  return src_row[t.o0] * t.w0 + src_row[t.o1] * t.w1;
}

ORBGPU_HD inline std::uint8_t resize_combine(int h0, int h1, const ResizeYTap& t) {
  const int v = (((t.w0 * (h0 >> 4)) >> 16) + ((t.w1 * (h1 >> 4)) >> 16) + 2) >> 2;
  return static_cast<std::uint8_t>(iclamp(v, 0, 255));
}

// One destination pixel from the source image (row pitch in bytes).
ORBGPU_HD inline std::uint8_t resize_pixel(const std::uint8_t* src, int src_pitch,
                                           const ResizeXTap& tx, const ResizeYTap& ty) {
  const int h0 = resize_row_sum(src + static_cast<long long>(ty.r0) * src_pitch, tx);
  const int h1 = resize_row_sum(src + static_cast<long long>(ty.r1) * src_pitch, tx);
  return resize_combine(h0, h1, ty);
}

// OpenCV replaces INTER_LINEAR by 2x2 area averaging when both scales are (within DBL_EPSILON)
// exactly 2, and copies when the size does not change.
enum class ResizeKind { Copy, Area2x, Linear };

ORBGPU_HD inline ResizeKind resize_kind(int src_w, int src_h, int dst_w, int dst_h) {
  if (src_w == dst_w && src_h == dst_h) return ResizeKind::Copy;
  const double sx = resize_scale(src_w, dst_w);
  const double sy = resize_scale(src_h, dst_h);
  const double eps = 2.220446049250313e-16;
  const double dx = sx - 2.0, dy = sy - 2.0;
  if ((dx < 0 ? -dx : dx) < eps && (dy < 0 ? -dy : dy) < eps) return ResizeKind::Area2x;
  return ResizeKind::Linear;
}

ORBGPU_HD inline std::uint8_t area2x_pixel(const std::uint8_t* src, int src_pitch, int X, int Y) {
  const std::uint8_t* r0 = src + static_cast<long long>(2 * Y) * src_pitch + 2 * X;
  const std::uint8_t* r1 = r0 + src_pitch;
  return static_cast<std::uint8_t>((r0[0] + r0[1] + r1[0] + r1[1] + 2) >> 2);
}

}  // namespace orbgpu::arith
