#pragma once
// One orbgpu-slam run: reads the sequence, extracts, tracks and maps, writes the outputs.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "orbgpu/slam/slam_system.hpp"
#include "slam_options.hpp"

namespace orbgpu::tools {

struct FrameStats {
  slam::FrameReport report;
  bool skipped = false;      // no stereo pair in the input, or its images could not be read
  std::string skip_reason;
  double features_ms = 0;    // extraction of both images and stereo matching
  // Its parts (FeaturePipeline::Times): unset on the Cuda backend, which extracts a pair as one
  // device submission.
  std::optional<double> left_extraction_ms, right_extraction_ms, stereo_matching_ms;
};

struct RunSummary {
  std::string mode;  // stereo or stereo-inertial
  std::string sequence_description;
  slam::StereoCamera camera;     // after rectification
  bool rectified_here = false;
  bool pipelined = false;        // Cuda: extraction of frame t+1 overlapped the tracking of frame t
  std::vector<FrameStats> frames;
  std::vector<std::string> warnings;
  std::size_t tracked = 0, lost = 0, skipped = 0, uninitialized = 0;
  std::size_t imu_carried = 0;  // frames whose pose the IMU alone gave (vision failed)
  std::size_t relocalizing = 0;     // frames after a loss not yet placed in the map (no pose)
  std::size_t relocalizations = 0;  // frames placed in the map again after a loss
  std::vector<slam::InertialEvent> inertial_events;
  std::size_t keyframes = 0, map_points = 0;
  int maps = 0;
  bool loop_closing = false;  // the run closed loops (a vocabulary, no --no-loop-closing)
  slam::LoopClosingStats loops;
  double wall_s = 0;
  double mean_tracking_ms = 0, mean_tracking_cpu_ms = 0, mean_features_ms = 0;
  double mean_local_mapping_ms = 0;  // per keyframe, both modes
  std::size_t mapped_keyframes = 0;  // keyframes local mapping processed
  bool kitti_trajectory = false;     // OUT/CameraTrajectoryKITTI.txt was written (KITTI input)
  std::size_t kitti_frames_without_pose = 0;  // its lines that repeat an earlier pose
  std::optional<double> ate_rmse_m;
  std::optional<double> kitti_t_rel, kitti_r_rel;  // % and deg/100 m; KITTI input with --gt
  std::string ate_note;
  // Map reuse: what --load-map read and --save-map wrote (file, keyframes, points, bytes, seconds).
  struct MapFile {
    std::string file;
    std::size_t keyframes = 0, points = 0;
    std::uintmax_t bytes = 0;
    double seconds = 0;
  };
  std::optional<MapFile> loaded_map, saved_map;
  std::size_t final_map_keyframes = 0, final_map_points = 0;  // the active map at the end
};

// Throws ToolError (usage) for unreadable input or an unwritable output folder.
RunSummary run_slam(const SlamOptions& options);

}  // namespace orbgpu::tools
