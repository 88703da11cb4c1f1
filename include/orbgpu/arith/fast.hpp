#pragma once
// FAST-9/16 segment test and score (cv::FAST, TYPE_9_16), algorithm 3.4, in a per-pixel form.
//
// fast_score() returns the largest threshold at which the pixel is still a corner, minus
// nothing more: a pixel is a corner at threshold t (0 <= t <= 255) exactly when
// fast_score() >= t. The score does not depend on t, so one score map serves both the
// initial and the fallback threshold. The 16-pixel ring has radius 3.
#include <cstdint>

#include "orbgpu/arith/hd.hpp"

namespace orbgpu::arith {

inline constexpr int kFastRadius = 3;

// Ring position k (0..15) as (dx, dy), in OpenCV's order.
ORBGPU_HD inline int fast_ring_dx(int k) {
  constexpr int dx[16] = {0, 1, 2, 3, 3, 3, 2, 1, 0, -1, -2, -3, -3, -3, -2, -1};
  return dx[k];
}
ORBGPU_HD inline int fast_ring_dy(int k) {
  constexpr int dy[16] = {3, 3, 2, 1, 0, -1, -2, -3, -3, -3, -2, -1, 0, 1, 2, 3};
  return dy[k];
}

// Score of the pixel at p (pitch in bytes): max over the 16 arcs of 9 consecutive ring pixels
// of max(min d, min -d), minus 1, where d = centre - ring. Can be negative (never a corner).
ORBGPU_HD inline int fast_score(const std::uint8_t* p, int pitch) {
  const int centre = p[0];
  int d[16];
  for (int k = 0; k < 16; ++k) d[k] = centre - p[fast_ring_dy(k) * pitch + fast_ring_dx(k)];
  int best = -256;
  // Keep this form (arcs seeded with their first pixel, comparisons, negation applied last).
  // The first form, seeded with +-1000 sentinels and combined as imax(best, imax(lo, -hi)),
  // is miscompiled by ptxas of CUDA 13.0 for sm_90: its SASS fuses the arcs into three-input
  // VIMNMX3 instructions and drops the negation of -hi for 15 of the 16 arcs, which explains
  // the wrong scores (about max d - 1) an H200 returned. This form's SASS negates all 16
  // (scripts/sass-dump.sh); tests/cuda/test_arith_on_device.cpp runs both forms on the device.
  for (int s = 0; s < 16; ++s) {
    int lo = d[s], hi = d[s];
    for (int j = 1; j < 9; ++j) {
      const int v = d[(s + j) & 15];
      if (v < lo) lo = v;
      if (v > hi) hi = v;
    }
    if (lo > best) best = lo;
    if (-hi > best) best = -hi;
  }
  return best - 1;
}

ORBGPU_HD inline int fast_clamp_threshold(int t) { return iclamp(t, 0, 255); }

// A necessary condition for being a corner at threshold t: every arc of 9 ring pixels contains
// two neighbouring compass pixels (ring positions 0, 4, 8, 12), so some neighbouring pair must
// both be brighter than centre + t, or both darker than centre - t. Rejects most pixels with
// four reads; fast_score() >= t still decides.
ORBGPU_HD inline bool fast_may_be_corner(const std::uint8_t* p, int pitch, int t) {
  const int c = p[0];
  const int q0 = p[3 * pitch], q4 = p[3], q8 = p[-3 * pitch], q12 = p[-3];
  const bool b0 = q0 > c + t, b4 = q4 > c + t, b8 = q8 > c + t, b12 = q12 > c + t;
  const bool d0 = q0 < c - t, d4 = q4 < c - t, d8 = q8 < c - t, d12 = q12 < c - t;
  return (b0 && b4) || (b4 && b8) || (b8 && b12) || (b12 && b0) || (d0 && d4) || (d4 && d8) ||
         (d8 && d12) || (d12 && d0);
}

// Score-map value of a pixel that fails fast_may_be_corner(): below every score fast_keep()
// accepts, so suppression treats it as 0 at the screened threshold and every higher one.
inline constexpr int kNotACorner = -1000;

// fast_score() where the pixel may be a corner at threshold t, kNotACorner where it cannot be
// one at t or above (fast_score() < t there): equal to fast_score() for every decision at t' >= t.
ORBGPU_HD inline int fast_screened_score(const std::uint8_t* p, int pitch, int t) {
  return fast_may_be_corner(p, pitch, t) ? fast_score(p, pitch) : kNotACorner;
}

// A rectangle of tested pixels [x0, x1] x [y0, y1] (inclusive), in one coordinate frame.
struct PixelZone {
  int x0, y0, x1, y1;
  ORBGPU_HD bool contains(int x, int y) const { return x >= x0 && x <= x1 && y >= y0 && y <= y1; }
  ORBGPU_HD bool empty() const { return x1 < x0 || y1 < y0; }
};

// Score-map value used by non-maximum suppression: the score where the pixel is a corner at
// threshold t inside the zone, 0 elsewhere (cv::FAST zero-fills the untested margin).
template <class Score>
ORBGPU_HD inline int fast_suppression_value(const Score* scores, int score_pitch, int x, int y,
                                            const PixelZone& zone, int t) {
  if (!zone.contains(x, y)) return 0;
  const int s = scores[static_cast<long long>(y) * score_pitch + x];
  return s >= t ? s : 0;
}

// Whether the corner at (x, y) survives 3x3 non-maximum suppression (strictly greater than all
// eight neighbours) inside its zone at threshold t. scores[] holds fast_score() per pixel
// (any signed integer type wide enough for -256..254).
template <class Score>
ORBGPU_HD inline bool fast_keep(const Score* scores, int score_pitch, int x, int y,
                                const PixelZone& zone, int t) {
  const int s = fast_suppression_value(scores, score_pitch, x, y, zone, t);
  if (s <= 0) return false;
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx)
      if ((dx != 0 || dy != 0) &&
          fast_suppression_value(scores, score_pitch, x + dx, y + dy, zone, t) >= s)
        return false;
  return true;
}

}  // namespace orbgpu::arith
