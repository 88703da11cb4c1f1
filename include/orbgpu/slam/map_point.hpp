#pragma once
// A 3D landmark: position, observations in keyframes, representative descriptor and the
// distance range over which ORB's scale pyramid can detect it.
#include <cstdint>
#include <map>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "orbgpu/scale_tables.hpp"
#include "orbgpu/slam/ordering.hpp"

namespace orbgpu::slam {

class KeyFrame;

class MapPoint {
 public:
  MapPoint(std::uint64_t id, const Eigen::Vector3d& position, KeyFrame* reference, cv::Mat descriptor);

  const std::uint64_t id;
  Eigen::Vector3d position;
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  // mean viewing direction
  cv::Mat descriptor;                                // 1 x 32
  double min_distance = 0, max_distance = 0;
  KeyFrame* reference;
  std::uint64_t first_kf_id;
  bool bad = false;
  MapPoint* replaced_by = nullptr;
  int visible = 1, found = 1;

  // Per-frame tracking scratch (valid when last_frame_seen / track_ref_frame match the frame).
  bool track_in_view = false;
  double proj_x = 0, proj_y = 0, proj_xr = 0, view_cos = 0;
  int predicted_level = 0;
  std::uint64_t track_ref_frame = UINT64_MAX, last_frame_seen = UINT64_MAX;
  // Local-mapping scratch.
  std::uint64_t fuse_candidate_kf = UINT64_MAX, ba_local_kf = UINT64_MAX;

  const std::map<KeyFrame*, int, ById<KeyFrame>>& observations() const { return obs_; }
  // Stereo observations count twice (ORB-SLAM's nObs).
  int observation_count() const { return n_obs_; }
  void add_observation(KeyFrame* kf, int index);
  // Removes the observation; a point left with at most two is marked bad.
  void erase_observation(KeyFrame* kf);
  bool is_in(const KeyFrame* kf) const;
  int index_in(const KeyFrame* kf) const;
  // Marks bad and detaches from every keyframe.
  void set_bad();
  // Moves all observations to `other` and marks this one bad.
  void replace(MapPoint* other);
  MapPoint* resolve();  // follows replaced_by
  double found_ratio() const { return static_cast<double>(found) / visible; }
  // The observed descriptor with the least median distance to the others.
  void compute_distinctive_descriptor();
  void update_normal_and_depth(const ScaleTables& scales);
  int predict_scale(double distance, const ScaleTables& scales, double log_scale_factor) const;

 private:
  std::map<KeyFrame*, int, ById<KeyFrame>> obs_;
  int n_obs_ = 0;
};

}  // namespace orbgpu::slam
