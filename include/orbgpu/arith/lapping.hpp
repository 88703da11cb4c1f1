#pragma once
// Output order (algorithm 4): keypoints outside the lapping area first in level/node order, those
// inside it (lap0 <= x <= lap1, level-0 pixels) after them in reverse encounter order.
#include "orbgpu/arith/hd.hpp"

namespace orbgpu::arith {

ORBGPU_HD inline bool in_lapping_area(float x, int lap0, int lap1) {
  return static_cast<float>(lap0) <= x && x <= static_cast<float>(lap1);
}

// Level-0 coordinate of a level coordinate: fl(v * scale[level]); level 0 is unchanged.
ORBGPU_HD inline float to_level0(float v, float scale, int level) {
  return level == 0 ? v : fmul(v, scale);
}

// Output slot of the k-th keypoint (in encounter order) given how many keypoints before it
// were outside (mono_before) and inside (lap_before) the area, out of n in total.
ORBGPU_HD inline int output_slot(bool in_area, int mono_before, int lap_before, int n) {
  return in_area ? n - 1 - lap_before : mono_before;
}

}  // namespace orbgpu::arith
