#pragma once
// Tunables of tracking and local mapping (ORB-SLAM2/3's published values by default).
#include <string>

namespace orbgpu::slam {

struct SlamConfig {
  double th_depth_baselines = 35.0;  // Stereo.ThDepth: close points are nearer than this many baselines
  double fps = 20.0;                 // Camera.fps: at most this many frames between keyframes
  int init_min_points = 500;         // stereo points needed to initialize a map
  int local_map_min_inliers = 30;    // fewer inliers after tracking the local map: lost
  bool sequential = false;           // local mapping in-line (deterministic) or in its own thread
  // With a vocabulary (FrameContext): how long relocalization is tried after a loss before a new
  // map is started.
  double relocalization_timeout_s = 5.0;
  // With a vocabulary: loop closing (LoopCloser) after local mapping.
  bool loop_closing = true;
  // With a CNN place descriptor: the retriever never scores the last this many keyframes (delta).
  int place_exclude_recent = 20;

  // Stereo-inertial (ORB-SLAM3's IMU_STEREO): needs the IMU in FrameContext.
  bool inertial = false;
  double inertial_keyframe_period_s = 0.5;  // a keyframe at least this often (ORB-SLAM3)
  double recently_lost_s = 5.0;             // how long the IMU alone carries the pose
  int inertial_window = 10;                 // keyframes of the inertial chain optimized by local BA
  int init_min_keyframes = 5;               // visual-inertial initialization: keyframes needed,
  double init_min_span_s = 1.0;             // the time they span,
  double init_min_rotation_rad = 0.1;       // and the rotation that makes the accel bias observable
  // Before each refinement of the IMU initialization, a visual-only global BA of this many
  // iterations restores the keyframe poses as vision alone sees them (0: refine on the poses as
  // they are, shaped by inertial BA with the previous bias estimate).
  int refinement_visual_ba_iterations = 20;
};

// Reads Stereo.ThDepth / ThDepth and Camera.fps / Camera1.fps from an ORB-SLAM3 settings file
// (absent keys keep `defaults`); throws std::runtime_error when the file cannot be read.
SlamConfig load_slam_settings(const std::string& path, SlamConfig defaults = {});

}  // namespace orbgpu::slam
