#pragma once
// A keyframe: a frame kept in the map, with its covisibility links and spanning-tree parent.
#include <cstdint>
#include <map>
#include <memory>
#include <set>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "orbgpu/place/bow_vector.hpp"
#include "orbgpu/slam/frame.hpp"
#include "orbgpu/slam/ordering.hpp"

namespace orbgpu::slam {

class MapPoint;

class KeyFrame {
 public:
  KeyFrame(std::uint64_t id, const Frame& frame);

  const std::uint64_t id;
  const std::uint64_t frame_id;
  const std::int64_t timestamp_ns;
  const std::shared_ptr<const FrameContext> ctx;
  const std::shared_ptr<const FrameFeatures> features;
  Rigid3 T_cw;
  bool bad = false;
  bool is_root = false;  // the first keyframe of a map is never culled and fixed in BA
  std::vector<MapPoint*> points;
  // Bag of words (only where the run has a vocabulary): for the keyframe database and
  // search_by_bow.
  place::BowVector bow;
  place::FeatureVector feature_vector;
  // --place-recognition cnn: the left image, held only until the loop closer has computed the
  // CNN global descriptor from it (then released), and that descriptor (unit length; empty
  // without one).
  cv::Mat place_image;
  std::vector<float> global_descriptor;

  // Stereo-inertial: the navigation state, the inertial chain (the previous and next keyframe in
  // time, culled ones skipped) and the IMU preintegrated from the previous keyframe.
  NavState nav;
  bool has_nav = false;
  KeyFrame* previous = nullptr;
  KeyFrame* next = nullptr;
  std::shared_ptr<ImuPreintegration> imu_from_previous;

  // Spanning tree; a bad keyframe keeps T_cp, its pose relative to its parent.
  KeyFrame* parent = nullptr;
  std::set<KeyFrame*, ById<KeyFrame>> children;
  Rigid3 T_cp;
  // Loops closed at this keyframe (both ends); such a keyframe is never culled.
  std::set<KeyFrame*, ById<KeyFrame>> loop_edges;

  // Local-mapping / tracking scratch.
  std::uint64_t ba_local_kf = UINT64_MAX, ba_fixed_kf = UINT64_MAX, fuse_target_kf = UINT64_MAX;
  std::uint64_t track_ref_frame = UINT64_MAX;

  int size() const { return features->size(); }
  void add_point(MapPoint* point, int index) { points.at(index) = point; }
  void erase_point(int index) { points.at(index) = nullptr; }
  void erase_point(const MapPoint* point);
  // Points (not bad) with at least `min_obs` observations.
  int tracked_points(int min_obs) const;
  std::vector<MapPoint*> valid_points() const;  // not bad, in keypoint order

  // Covisibility: weights = shared map points (links need >= 15, or the best one).
  void update_connections();
  const std::map<KeyFrame*, int, ById<KeyFrame>>& connections() const { return weights_; }
  int weight(KeyFrame* other) const;
  std::vector<KeyFrame*> best_covisibles(int n) const;  // by weight desc, then id asc
  std::vector<KeyFrame*> covisibles() const { return ordered_; }
  void add_connection(KeyFrame* other, int weight);
  void erase_connection(KeyFrame* other);
  // Detaches from points and neighbours, re-parents its children; the root and keyframes with
  // loop edges are never removed.
  // While the keyframe is pinned (a loop or relocalization candidate in use) the removal waits
  // until the last unpin().
  void set_bad();
  void pin() { ++pins_; }
  void unpin();
  bool removal_pending() const { return removal_pending_; }

 private:
  void reorder();
  void unlink_inertial_chain();
  std::map<KeyFrame*, int, ById<KeyFrame>> weights_;
  std::vector<KeyFrame*> ordered_;
  bool first_connection_ = true;
  int pins_ = 0;
  bool removal_pending_ = false;
};

}  // namespace orbgpu::slam
