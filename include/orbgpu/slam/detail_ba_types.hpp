#pragma once
// The copied state of a local bundle adjustment (internal to LocalBundleAdjustment).
#include <array>

#include "orbgpu/slam/reprojection_cost.hpp"
#include "orbgpu/slam/rigid.hpp"

namespace orbgpu::slam {
class KeyFrame;
class MapPoint;
}  // namespace orbgpu::slam

namespace orbgpu::slam::detail {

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
