#pragma once
// Local bundle adjustment (Ceres) around a keyframe: it and its covisible keyframes are
// optimized with every point they see; other keyframes seeing those points, and a map's root,
// stay fixed. Huber costs for five iterations, then observations over the chi-square
// thresholds are dropped and ten more iterations run without the robust cost; observations
// still over the thresholds are erased from the map.
//
// Three phases so that the solve can run without the map lock: gather (under the lock),
// solve (touches nothing of the map), apply (under the lock; skips objects culled meanwhile).
#include <cstdint>
#include <vector>

#include "orbgpu/scale_tables.hpp"
#include "orbgpu/slam/detail_ba_types.hpp"

namespace orbgpu::slam {

class KeyFrame;
class MapPoint;

class LocalBundleAdjustment {
 public:
  explicit LocalBundleAdjustment(KeyFrame* keyframe);
  void solve();
  // Returns the number of observations erased as outliers.
  int apply(const ScaleTables& scales);

  int optimized_keyframes() const { return n_local_; }
  int fixed_keyframes() const { return static_cast<int>(kfs_.size()) - n_local_; }
  int points() const { return static_cast<int>(points_.size()); }
  int observations() const { return static_cast<int>(edges_.size()); }

 private:
  std::vector<detail::BaKeyFrame> kfs_;
  std::vector<detail::BaPoint> points_;
  std::vector<detail::BaEdge> edges_;
  int n_local_ = 0;
};

}  // namespace orbgpu::slam
