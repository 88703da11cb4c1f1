#pragma once
// The copied state of a local bundle adjustment (internal to LocalBundleAdjustment).
#include <array>

#include "orbgpu/slam/rigid.hpp"

namespace orbgpu::slam {
class KeyFrame;
class MapPoint;
}  // namespace orbgpu::slam

namespace orbgpu::slam::detail {

// One keypoint observation with the camera it was seen by.
struct Observation {
  double u = 0, v = 0, ur = -1;  // ur < 0: monocular
  double sqrt_info = 1;          // 1 / sigma of the keypoint's octave
  double fx = 0, fy = 0, cx = 0, cy = 0, bf = 0;
};

struct BaKeyFrame {
  KeyFrame* kf;
  Rigid3 T0;
  std::array<double, 6> update{};  // rotation vector, translation
  bool fixed;
};

struct BaPoint {
  MapPoint* point;
  std::array<double, 3> X;
};

struct BaEdge {
  int kf;     // into kfs_
  int point;  // into points_
  int index;  // keypoint index in the keyframe
  Observation obs;
  bool outlier = false;
};

}  // namespace orbgpu::slam::detail
