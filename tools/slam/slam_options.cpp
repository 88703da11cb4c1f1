#include "slam_options.hpp"

#include <exception>

#include <CLI/CLI.hpp>

#include "common/command_line.hpp"
#include "common/extractor_flags.hpp"
#include "common/tool_error.hpp"
#include "slam_help.hpp"

namespace orbgpu::tools {

bool parse_slam_options(int argc, char** argv, SlamOptions& options) {
  CLI::App app{
      "Stereo and stereo-inertial SLAM (tracking, local mapping and loop closing in the ORB-SLAM3 "
      "architecture) on orbgpu features. Writes OUT/CameraTrajectory.txt, OUT/KeyFrameTrajectory.txt (TUM: timestamp "
      "tx ty tz qx qy qz qw, cam0 in the world: cam0 of the first frame in stereo mode, the gravity-aligned frame (z up) once "
      "stereo-inertial mode has initialized the IMU), for KITTI input also OUT/CameraTrajectoryKITTI.txt (KITTI "
      "poses, a line per frame of times.txt) and OUT/stats.json.",
      "orbgpu-slam"};
  apply_help_style(app, kSlamHelp);
  std::string backend = "reference";
  std::string settings;
  bool quiet = false;
  ExtractorFlags flags;
  app.add_option("SEQUENCE", options.sequence, "EuRoC/ASL folder (holding mav0/) or KITTI odometry sequence folder")
      ->required();
  app.add_option("--out,-o", options.out_dir, "Output folder")->required();
  app.add_option("--backend", backend, "Feature backend: reference, portable or cuda")->capture_default_str();
  app.add_option("--mode", options.mode,
                 "stereo or stereo-inertial (default: stereo-inertial where the sequence has imu0/, else stereo)")
      ->check(CLI::IsMember({"stereo", "stereo-inertial"}));
  app.add_flag("--sequential", options.slam.sequential,
               "Local mapping in-line after each keyframe (deterministic: byte-identical output)");
  app.add_flag("--gt", options.gt,
               "Evaluate against the sequence's ground truth: EuRoC ATE (SE(3), body frame); KITTI ATE and "
               "t_rel / r_rel against SEQUENCE/poses.txt or dataset/poses/NN.txt");
  app.add_option("--max-frames", options.max_frames, "Process only the first N frames (0: all)");
  app.add_flag("--quiet", quiet, "No progress (a bar on a terminal, else a line every 10 % of the frames or 10 s)");
  app.add_option("--vocabulary", options.vocabulary,
                 "Bag-of-words vocabulary for relocalization after a loss (default: the one the build trains)");
  app.add_option("--save-map", options.save_map,
                 "Write the map (keyframes, map points, camera) to FILE at the end of the run (docs/slam.md, map reuse)");
  CLI::Option* load_map =
      app.add_option("--load-map", options.load_map,
                     "Start from the map in FILE (from --save-map, same calibration): the first frames relocalize in "
                     "it, new keyframes extend it; stereo mode unless --mode stereo-inertial (which goes on inertially in a map "
                     "saved after the IMU initialization, and initializes anew in any other)");
  app.add_flag("--localize", options.localize,
               "With --load-map: localization only, no keyframes or map points are added and relocalization never "
               "gives up for a new map")
      ->needs(load_map);
  bool no_loop_closing = false;
  app.add_flag("--no-loop-closing", no_loop_closing,
               "No loop closing (it runs where the vocabulary is loaded: detection, verification, correction)");
  app.add_option("--place-recognition", options.place_recognition,
                 "Loop candidates by bag of words (bow) or by a CNN global descriptor with the adaptive gate (cnn, "
                 "needs --vpr-model; its candidates are verified as BoW's; docs/vpr.md)")
      ->check(CLI::IsMember({"bow", "cnn"}))
      ->capture_default_str();
  app.add_option("--vpr-model", options.vpr_model,
                 "With --place-recognition cnn: the .orbnet model (orbgpu-vpr-convert) computing each keyframe's "
                 "descriptor, on the GPU with --backend cuda where one exists, else on the CPU");
  CLI::Option* exclude_recent =
      app.add_option("--vpr-exclude-recent", options.slam.place_exclude_recent,
                     "With --place-recognition cnn: the last N keyframes are never loop candidates (the gate's delta; "
                     "fewer for sequences with few keyframes per revisit)")
          ->check(CLI::NonNegativeNumber)
          ->capture_default_str();
  app.add_option("--relocalization-timeout", options.slam.relocalization_timeout_s,
                 "Seconds of failed relocalization after which a new map is started")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--recently-lost", options.slam.recently_lost_s,
                 "Stereo-inertial: seconds the IMU alone carries the pose after vision fails")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  flags.add_to(app, settings, "Ignored for stereo (pinhole stereo uses lapping {0, 0})",
               "ORB-SLAM3 settings YAML: ORBextractor.*, Stereo.ThDepth, Camera.fps");
  if (!parse_command_line(app, argc, argv)) return false;
  options.slam.loop_closing = !no_loop_closing;
  if (options.place_recognition == "cnn" && options.vpr_model.empty())
    usage_error("--place-recognition cnn needs --vpr-model FILE (an .orbnet model, docs/vpr.md)");
  if (options.place_recognition != "cnn" && !options.vpr_model.empty())
    usage_error("--vpr-model is used only with --place-recognition cnn");
  if (options.place_recognition != "cnn" && exclude_recent->count() > 0)
    usage_error("--vpr-exclude-recent is used only with --place-recognition cnn");
  if (options.place_recognition == "cnn" && no_loop_closing)
    usage_error("--place-recognition cnn finds loop candidates: it cannot go with --no-loop-closing");
  try {
    options.backend = parse_backend(backend);
  } catch (const std::exception& e) {
    usage_error(std::string("--backend: ") + e.what());
  }
  options.extractor = flags.resolve(settings);
  if (!settings.empty()) {
    try {
      const slam::SlamConfig defaults = options.slam;
      options.slam = slam::load_slam_settings(settings, defaults);
      options.fps_from_settings = options.slam.fps != defaults.fps;
    } catch (const std::exception& e) {
      usage_error(std::string("--settings: ") + e.what());
    }
  }
  options.progress = !quiet;
  return true;
}

}  // namespace orbgpu::tools
