// orbgpu-slam: stereo SLAM on orbgpu features (see slam_options.cpp for the command line).
#include <cstdio>
#include <iostream>
#include <string>

#include "common/tool_main.hpp"
#include "slam_options.hpp"
#include "slam_run.hpp"

namespace {

int run(int argc, char** argv) {
  orbgpu::tools::SlamOptions options;
  if (!orbgpu::tools::parse_slam_options(argc, argv, options)) return 0;
  const orbgpu::tools::RunSummary s = orbgpu::tools::run_slam(options);
  const double fps = s.wall_s > 0 ? static_cast<double>(s.frames.size()) / s.wall_s : 0.0;
  std::printf("orbgpu-slam: %s, %zu frames (%zu tracked, %zu carried by the IMU, %zu lost, %zu relocalizing, %zu skipped, %zu not initialized), %zu keyframes, "
              "%zu map points, %d map(s), %s, %.1f FPS; per frame %.2f ms features, %.2f ms tracking (%.2f ms CPU); "
              "%.2f ms local mapping per keyframe (%zu keyframes mapped)\n",
              s.mode.c_str(), s.frames.size(), s.tracked, s.imu_carried, s.lost, s.relocalizing, s.skipped, s.uninitialized, s.keyframes, s.map_points, s.maps,
              s.loop_closing ? (std::to_string(s.loops.accepted) + " loop(s) accepted").c_str() : "no loop closing", fps,
              s.mean_features_ms, s.mean_tracking_ms, s.mean_tracking_cpu_ms, s.mean_local_mapping_ms,
              s.mapped_keyframes);
  if (s.loops.retriever.enabled) {
    const auto& r = s.loops.retriever;
    std::printf("orbgpu-slam: CNN place recognition (%s): %d keyframes described, %.2f ms each; %d survivors of the "
                "gate, %d passed to verification, %d loop(s) accepted\n",
                r.model.c_str(), r.described, r.described > 0 ? r.descriptor_ms / r.described : 0.0, r.survivors,
                r.candidates, r.accepted);
  }
  if (s.kitti_trajectory) {
    std::printf("orbgpu-slam: KITTI poses in %s/CameraTrajectoryKITTI.txt, one line per frame (%zu without a pose "
                "repeat the pose before them)\n",
                options.out_dir.c_str(), s.kitti_frames_without_pose);
  }
  if (s.ate_rmse_m) std::printf("orbgpu-slam: ATE RMSE %.4f m (%s)\n", *s.ate_rmse_m, s.ate_note.c_str());
  else if (!s.ate_note.empty()) std::printf("orbgpu-slam: %s\n", s.ate_note.c_str());
  if (s.kitti_trajectory && s.ate_rmse_m) {
    if (s.kitti_t_rel && s.kitti_r_rel) {
      std::printf("orbgpu-slam: KITTI t_rel %.4f %%, r_rel %.4f deg/100 m (windows 100..800 m)\n", *s.kitti_t_rel,
                  *s.kitti_r_rel);
    } else {
      std::printf("orbgpu-slam: KITTI t_rel / r_rel n/a: the trajectory is shorter than the 100 m window "
                  "(orbgpu-eval --kitti-windows scales them)\n");
    }
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return orbgpu::tools::tool_main("orbgpu-slam", 1, run, argc, argv); }
