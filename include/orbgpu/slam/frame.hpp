#pragma once
// One tracked stereo frame: features, pose and the map point matched to each keypoint.
#include <cstdint>
#include <memory>
#include <vector>

#include "orbgpu/slam/frame_features.hpp"
#include "orbgpu/slam/imu_types.hpp"
#include "orbgpu/slam/rigid.hpp"

namespace orbgpu::slam {

class MapPoint;
class KeyFrame;
class ImuPreintegration;

struct Frame {
  std::uint64_t id = 0;
  std::int64_t timestamp_ns = 0;
  std::shared_ptr<const FrameContext> ctx;
  std::shared_ptr<const FrameFeatures> features;
  std::vector<MapPoint*> points;  // per keypoint, null when unmatched
  std::vector<char> outlier;      // per keypoint, set by pose optimization
  Rigid3 T_cw;
  KeyFrame* reference = nullptr;
  // Stereo-inertial runs: the body's navigation state (valid once the IMU is initialized) and the
  // IMU preintegrated since the previous frame and since the last keyframe (null before either).
  NavState nav;
  bool has_nav = false;
  std::shared_ptr<const ImuPreintegration> imu_from_last_frame, imu_from_last_keyframe;
  // --place-recognition cnn, a lost frame: the CNN descriptor of its left image (threaded: of an
  // earlier lost frame's, the newest finished), computed outside the map's lock
  // (LoopCloser::describe_lost_frame), for the retriever's relocalization candidates; else empty.
  std::vector<float> place_descriptor;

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
  // T_cw from nav (body pose and the camera's place on the body), and the reverse.
  void set_pose_from_nav();
  void set_nav_pose_from_camera();
};

// The camera pose T_cw of a body pose and the body pose of a camera pose.
Rigid3 camera_pose_of(const NavState& nav, const Rigid3& T_bc);
void set_body_pose(NavState& nav, const Rigid3& T_cw, const Rigid3& T_bc);

}  // namespace orbgpu::slam
