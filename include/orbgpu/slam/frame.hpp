#pragma once
// One tracked stereo frame: features, pose and the map point matched to each keypoint.
#include <cstdint>
#include <memory>
#include <vector>

#include "orbgpu/slam/frame_features.hpp"
#include "orbgpu/slam/rigid.hpp"

namespace orbgpu::slam {

class MapPoint;
class KeyFrame;

struct Frame {
  std::uint64_t id = 0;
  std::int64_t timestamp_ns = 0;
  std::shared_ptr<const FrameContext> ctx;
  std::shared_ptr<const FrameFeatures> features;
  std::vector<MapPoint*> points;  // per keypoint, null when unmatched
  std::vector<char> outlier;      // per keypoint, set by pose optimization
  Rigid3 T_cw;
  KeyFrame* reference = nullptr;

  Frame() = default;
  Frame(std::uint64_t id, std::int64_t timestamp_ns, std::shared_ptr<const FrameContext> ctx,
        std::shared_ptr<const FrameFeatures> features);

  int size() const { return features ? features->size() : 0; }
  // The world position of keypoint i from its stereo depth (which must be > 0).
  Eigen::Vector3d unproject_world(int i) const;
  // Whether `point` projects into this frame within its scale-invariance distance range and
  // under 60 degrees of its mean viewing direction; fills the point's tracking projection.
  bool is_in_frustum(MapPoint& point, double viewing_cos_limit) const;
  int matched_points() const;
};

}  // namespace orbgpu::slam
