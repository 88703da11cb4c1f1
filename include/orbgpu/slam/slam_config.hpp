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
};

// Reads Stereo.ThDepth / ThDepth and Camera.fps / Camera1.fps from an ORB-SLAM3 settings file
// (absent keys keep `defaults`); throws std::runtime_error when the file cannot be read.
SlamConfig load_slam_settings(const std::string& path, SlamConfig defaults = {});

}  // namespace orbgpu::slam
