#pragma once
// Tracking (ORB-SLAM's Tracking for stereo): stereo initialization, constant-velocity motion
// model, fallback against the reference keyframe, local-map tracking, the keyframe decision and,
// with a Relocalizer, relocalization in the same map after a loss. The caller holds the map's mutex around track().
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "orbgpu/slam/frame.hpp"
#include "orbgpu/slam/imu_preintegration.hpp"
#include "orbgpu/slam/map.hpp"
#include "orbgpu/slam/motion_prior.hpp"
#include "orbgpu/slam/relocalizer.hpp"
#include "orbgpu/slam/slam_config.hpp"

namespace orbgpu::slam {

// RecentlyLost (stereo-inertial): vision failed, the IMU carries the pose for a bounded time.
// Relocalizing: lost, and this frame was not relocalized in the map (it has no pose).
enum class TrackingState { NotInitialized, Ok, RecentlyLost, Lost, Relocalizing };
std::string to_string(TrackingState state);

struct TrackResult {
  TrackingState state = TrackingState::NotInitialized;
  int inliers = 0;                   // map points matched (inliers of the last optimization)
  KeyFrame* new_keyframe = nullptr;  // created at this frame: hand to local mapping
  bool initialized = false;          // a (new) map was started at this frame
  bool motion_model = false;         // tracked with the motion model (else reference keyframe)
  bool relocalized = false;          // placed in the map again after a loss
  // Tracking gave up (lost without a relocalizer, or relocalization timed out): the caller
  // resets, and the next frame starts a new map.
  bool reset_map = false;
};

// Localization only: a track with fewer inliers than this also tries relocalization (the
// relocalizer's acceptance count).
constexpr int kWeakLocalizationInliers = 50;

class Tracker {
 public:
  Tracker(Map& map, SlamConfig config)
      : map_(map), config_(config), prior_(std::make_unique<ConstantVelocityPrior>()) {}
  // The motion prior tracking predicts with (constant velocity until replaced).
  void set_motion_prior(std::unique_ptr<MotionPrior> prior) { prior_ = std::move(prior); }
  const MotionPrior& motion_prior() const { return *prior_; }
  // Relocalization after a loss (null: none, a loss asks for a new map). The relocalizer gets
  // every keyframe the tracker creates; it must outlive the tracker's use of it.
  void set_relocalizer(Relocalizer* relocalizer) { relocalizer_ = relocalizer; }

  TrackResult track(Frame frame, bool local_mapping_idle, int queued_keyframes);
  // Map reuse (the map was loaded before the first frame, with a relocalizer): the first frames
  // relocalize in it instead of starting a map. `localization_only`: no keyframe is created, and
  // relocalization never gives up for a new map. Stereo-inertial: the first new keyframe follows
  // the newest loaded one in the inertial chain (with no IMU between them: the relocalization
  // breaks it), so inertial local BA reaches into the loaded keyframes. Under the map lock.
  void start_in_loaded_map(bool localization_only);
  // Forgets the map after a loss; the next frame starts a new map at the last tracked pose.
  void reset();

  // Stereo-inertial: the IMU's bias estimate (zero until the IMU is initialized) and whether it
  // is; on_world_changed() takes the tracker's state into a world the initialization (or its
  // refinement) rotated, x_new = T_new_old x_old, with the estimated bias and the latest
  // keyframe of the inertial chain (under the map lock).
  const ImuBias& bias_estimate() const { return bias_; }
  bool imu_initialized() const { return imu_initialized_; }
  void on_world_changed(const Rigid3& T_new_old, const ImuBias& bias, const KeyFrame* latest);
  // Map reuse in a stereo-inertial run: the loaded map's IMU was initialized with this bias
  // estimate (its world is gravity-aligned); the velocity comes back after relocalization.
  void restore_imu_initialization(const ImuBias& bias);
  // A loop correction moved the map around the last tracked frame by x_new = T_new_old x_old: the
  // last frame's pose (and navigation state) moves with it (under the map lock).
  void on_map_corrected(const Rigid3& T_new_old);

  // The frame of the last track() call, with its pose and reference keyframe.
  const Frame& last_frame() const { return last_; }
  TrackingState state() const { return state_; }

 private:
  bool initialize();
  bool relocalize();
  bool relocalize_in_map();
  void mark_relocalized();
  bool try_relocalizing_weak_track();
  void restore_nav();
  void update_last_frame();
  bool track_motion_model();
  bool track_from_prediction();
  void optimize_current_pose();
  bool track_reference_keyframe();
  bool track_local_map();
  void update_local_map();
  void search_local_points();
  int discard_outliers();
  bool decide_keyframe(bool local_mapping_idle, int queued_keyframes) const;
  KeyFrame* create_keyframe();

  Map& map_;
  SlamConfig config_;
  TrackingState state_ = TrackingState::NotInitialized;
  Frame current_, last_;
  Rigid3 last_T_cr_;             // last frame relative to its reference keyframe
  Rigid3 last_good_pose_;        // where a new map starts after a loss
  std::unique_ptr<MotionPrior> prior_;
  Relocalizer* relocalizer_ = nullptr;
  std::int64_t lost_since_ns_ = 0;   // the frame tracking was lost at
  bool lost_since_next_frame_ = false;  // a loaded map: the relocalization timeout starts at the first frame
  bool localization_only_ = false;
  bool relocalized_ = false;
  bool nav_lost_ = false;  // stereo-inertial: relocalized, the velocity is not known yet
  std::uint64_t last_relocalization_frame_id_ = 0;
  // Stereo-inertial.
  std::unique_ptr<ImuPreintegration> since_keyframe_;  // the IMU since the last keyframe
  bool chain_broken_ = false;                          // an interval since then had no IMU
  ImuBias bias_;
  bool imu_initialized_ = false;
  bool has_prediction_ = false;  // the motion prior predicted current_ (pose and state below)
  Rigid3 predicted_T_cw_;
  NavState predicted_nav_;
  std::int64_t last_visual_ok_ns_ = 0;
  KeyFrame* reference_ = nullptr;
  KeyFrame* last_keyframe_ = nullptr;
  KeyFrame* loaded_chain_end_ = nullptr;  // the newest loaded keyframe until a keyframe follows it
  std::uint64_t last_keyframe_frame_id_ = 0;
  int inliers_ = 0;
  std::vector<KeyFrame*> local_keyframes_;
  std::vector<MapPoint*> local_points_;
  std::vector<std::unique_ptr<MapPoint>> temporary_points_;  // visual odometry points of the last frame
};

}  // namespace orbgpu::slam
