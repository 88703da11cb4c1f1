#include "slam_run.hpp"

#include <chrono>
#include <filesystem>
#include <iostream>

#include "ate_report.hpp"
#include "common/progress_display.hpp"
#include "common/tool_error.hpp"
#include "feature_pipeline.hpp"
#include "kitti_trajectory.hpp"
#include "orbgpu/io/euroc.hpp"
#include "orbgpu/io/stereo_sequence.hpp"
#include "orbgpu/slam/frame_context.hpp"
#include "orbgpu/slam/trajectory_io.hpp"
#include "place_descriptor.hpp"
#include "run_vocabulary.hpp"
#include "stats_json.hpp"

namespace orbgpu::tools {

namespace {
using Clock = std::chrono::steady_clock;

// "k/N status" after the bar; "orbgpu-slam: frame k/N (p %): status" in a log.
std::string frame_progress_text(ProgressDisplay::Mode mode, std::size_t done, std::size_t total, const std::string& status) {
  const std::string count = std::to_string(done) + "/" + std::to_string(total);
  if (mode == ProgressDisplay::Mode::terminal) return count + " " + status;
  return "orbgpu-slam: frame " + count + " (" + std::to_string(100 * done / total) + " %): " + status;
}
}  // namespace

RunSummary run_slam(const SlamOptions& options) {
  std::unique_ptr<vpr::GlobalDescriptor> place_descriptor = load_place_descriptor(options);
  // A second instance for the tracking thread's relocalization (an instance serves one thread).
  std::unique_ptr<vpr::GlobalDescriptor> relocalization_descriptor = load_place_descriptor(options);
  std::unique_ptr<io::StereoSequence> sequence;
  try {
    sequence = io::StereoSequence::open(options.sequence);
  } catch (const std::exception& e) {
    usage_error(e.what());
  }
  std::error_code ec;
  std::filesystem::create_directories(options.out_dir, ec);
  if (ec) usage_error("cannot create " + options.out_dir + ": " + ec.message());

  slam::SlamConfig config = options.slam;
  if (!options.fps_from_settings) config.fps = sequence->rig().fps;
  std::unique_ptr<FeaturePipeline> features;
  try {
    features = std::make_unique<FeaturePipeline>(options.extractor, options.backend);
  } catch (const std::exception& e) {
    usage_error(std::string("--backend ") + to_string(options.backend) + ": " + e.what());
  }
  slam::FrameContext context;
  try {
    context.camera = slam::camera_of(sequence->rig());
    context.imu.T_bc = slam::rigid_of(sequence->rig().T_b_c0);
  } catch (const std::exception& e) {
    usage_error(options.sequence + ": " + e.what());
  }
  const bool has_imu = sequence->imu_calibration().has_value();
  // A loaded map is tracked in stereo mode unless --mode stereo-inertial asks for its inertial state.
  const bool default_inertial = has_imu && options.load_map.empty();
  const std::string mode = options.mode.empty() ? (default_inertial ? "stereo-inertial" : "stereo") : options.mode;
  if (!options.save_map.empty()) {
    // Checked now rather than after the run.
    const std::filesystem::path target(options.save_map);
    const std::filesystem::path dir = target.has_parent_path() ? target.parent_path() : std::filesystem::path(".");
    std::error_code ec;
    if (!std::filesystem::is_directory(dir, ec)) usage_error("--save-map: the folder " + dir.string() + " does not exist");
    if (std::filesystem::is_directory(target, ec)) usage_error("--save-map: " + target.string() + " is a folder");
  }
  config.inertial = mode == "stereo-inertial";
  if (config.inertial && !has_imu)
    usage_error("--mode stereo-inertial needs an IMU, and " + options.sequence + " has no mav0/imu0/data.csv");
  if (config.inertial) {
    try {
      context.imu = slam::imu_calibration_of(sequence->rig(), *sequence->imu_calibration());
      context.has_imu = true;
    } catch (const std::exception& e) {
      usage_error(options.sequence + ": mav0/imu0/sensor.yaml: " + e.what());
    }
  }
  RunVocabulary vocabulary = load_run_vocabulary(options.vocabulary);
  context.vocabulary = vocabulary.vocabulary;
  if (!context.vocabulary)
    std::cerr << "orbgpu-slam: warning: relocalization is off (" << vocabulary.file << "): a loss starts a new map\n";
  context.scales = features->scales();
  context.th_depth = config.th_depth_baselines * context.camera.baseline();
  if (place_descriptor && !context.vocabulary)
    usage_error("--place-recognition cnn verifies its candidates by bag of words and needs a vocabulary (" +
                vocabulary.file + ")");
  slam::SlamSystem system(context, config, std::move(place_descriptor), std::move(relocalization_descriptor));
  std::optional<RunSummary::MapFile> loaded_map;
  if (!options.load_map.empty()) {
    if (!context.vocabulary) usage_error("--load-map needs a vocabulary to relocalize in the map (" + vocabulary.file + ")");
    const auto t0 = Clock::now();
    try {
      const slam::MapFileSummary m = system.load_map(options.load_map, options.localize);
      loaded_map = RunSummary::MapFile{options.load_map, m.keyframes, m.points, m.bytes,
                                       std::chrono::duration<double>(Clock::now() - t0).count()};
    } catch (const std::exception& e) {
      usage_error(std::string("--load-map: ") + e.what());
    }
    std::cerr << "orbgpu-slam: loaded " << loaded_map->keyframes << " keyframes and " << loaded_map->points
              << " map points from " << options.load_map << " in " << loaded_map->seconds << " s"
              << (options.localize ? " (localization only)" : "") << '\n';
  }
  features->set_calibration(
      StereoCalibration{static_cast<float>(context.camera.fx), static_cast<float>(context.camera.bf)});

  RunSummary summary;
  summary.mode = mode;
  summary.loaded_map = loaded_map;
  summary.sequence_description = sequence->description();
  summary.camera = context.camera;
  summary.rectified_here = sequence->rig().rectified_here;
  summary.pipelined = features->pipelined();
  summary.warnings = sequence->warnings();
  for (const auto& w : summary.warnings) std::cerr << "orbgpu-slam: warning: " << w << '\n';
  const std::vector<io::InputFrame>& input = sequence->input_frames();
  // Frames are numbered as in the input (cam0's data.csv, KITTI's times.txt); a frame without a
  // stereo pair is skipped and counted as such.
  std::size_t n = input.size();
  if (options.max_frames > 0 && options.max_frames < n) n = options.max_frames;
  summary.frames.resize(n);
  std::vector<std::size_t> paired;  // input index of every frame with a pair
  for (std::size_t k = 0; k < n; ++k) {
    summary.frames[k].report.timestamp_ns = input[k].timestamp_ns;
    if (input[k].pair) {
      paired.push_back(k);
    } else {
      summary.frames[k].skipped = true;
      summary.frames[k].skip_reason = input[k].skip_reason;
      ++summary.skipped;
    }
  }
  ProgressDisplay progress(ProgressDisplay::mode_for_stderr(options.progress), {});

  // Loads and submits the next readable frame from paired[j] on; unreadable ones are skipped.
  std::size_t next = 0;
  std::int64_t next_timestamp = 0;
  cv::Mat next_left;  // kept for the keyframes' CNN descriptors
  slam::ImuMeasurements next_imu;  // since the last frame given to the system
  std::int64_t imu_until = INT64_MIN;
  const auto submit_from = [&](std::size_t j) {
    for (; j < paired.size(); ++j) {
      const std::size_t k = paired[j];
      const std::size_t pair = *input[k].pair;
      try {
        const cv::Mat left = sequence->load_left(pair), right = sequence->load_right(pair);
        features->submit(left, right);
        next_left = left;
        next_timestamp = sequence->timestamp_ns(pair);
        next_imu = slam::to_measurements(sequence->imu_between(imu_until, next_timestamp));
        imu_until = next_timestamp;
        return j;
      } catch (const io::DatasetError& e) {
        FrameStats& stats = summary.frames[k];
        stats.skipped = true;
        stats.skip_reason = e.what();
        std::cerr << progress.interrupt() << "orbgpu-slam: warning: frame " << k << " skipped: " << e.what() << '\n';
        ++summary.skipped;
      }
    }
    return paired.size();
  };

  const auto start = Clock::now();
  std::size_t loaded = 0;
  next = submit_from(0);
  while (next < paired.size()) {
    const std::size_t i = paired[next];
    const std::int64_t timestamp = next_timestamp;
    const slam::ImuMeasurements imu = std::move(next_imu);
    const cv::Mat left = next_left;
    FrameStats& stats = summary.frames[i];
    FeaturePipeline::Times times;
    StereoFeatures f = features->take(times);
    stats.features_ms = times.total_ms;
    stats.left_extraction_ms = times.left_ms;
    stats.right_extraction_ms = times.right_ms;
    stats.stereo_matching_ms = times.stereo_matching_ms;
    next = submit_from(next + 1);  // the GPU extracts the next frame while frame i is tracked
    ++loaded;
    stats.report = system.process(timestamp, std::move(f), imu, left);
    const auto& r = stats.report;
    if (r.new_map && system.maps() > 1)
      std::cerr << progress.interrupt() << "orbgpu-slam: new map #" << system.maps() << " initialized at frame " << i
                << " (tracking was lost" << (context.vocabulary ? " and not relocalized in time" : "") << ")\n";
    if (r.relocalized) std::cerr << progress.interrupt() << "orbgpu-slam: relocalized at frame " << i << " in the same map\n";
    if (r.state == slam::TrackingState::Lost)
      std::cerr << progress.interrupt() << "orbgpu-slam: tracking lost at frame " << i << " (timestamp "
                << r.timestamp_ns << ")\n";
    summary.tracked += r.state == slam::TrackingState::Ok ? 1 : 0;
    summary.imu_carried += r.state == slam::TrackingState::RecentlyLost ? 1 : 0;
    summary.lost += r.state == slam::TrackingState::Lost ? 1 : 0;
    summary.relocalizing += r.state == slam::TrackingState::Relocalizing ? 1 : 0;
    summary.relocalizations += r.relocalized ? 1 : 0;
    summary.uninitialized += r.state == slam::TrackingState::NotInitialized ? 1 : 0;
    summary.mean_tracking_ms += r.tracking_ms;
    summary.mean_tracking_cpu_ms += r.tracking_cpu_ms;
    summary.mean_features_ms += stats.features_ms;
    summary.map_points = static_cast<std::size_t>(r.map_points);
    const std::string status = to_string(r.state) + ", " + std::to_string(r.tracked_points) + " points, " +
                               std::to_string(r.map_keyframes) + " keyframes";
    progress.update(i + 1, n, [&](ProgressDisplay::Mode mode, double) { return frame_progress_text(mode, i + 1, n, status); });
  }
  system.flush();
  summary.wall_s = std::chrono::duration<double>(Clock::now() - start).count();
  progress.finish();
  if (loaded == 0 && n > 0) usage_error("no frame of " + options.sequence + " could be read");
  if (loaded > 0) {
    summary.mean_tracking_ms /= static_cast<double>(loaded);
    summary.mean_tracking_cpu_ms /= static_cast<double>(loaded);
    summary.mean_features_ms /= static_cast<double>(loaded);
  }
  const auto camera = system.camera_trajectory();
  const auto keyframes = system.keyframe_trajectory();
  const std::filesystem::path out(options.out_dir);
  try {
    slam::write_tum(out / "CameraTrajectory.txt", camera);
    slam::write_tum(out / "KeyFrameTrajectory.txt", keyframes);
    if (!io::find_mav0(options.sequence)) {  // KITTI odometry, by StereoSequence::open's rule
      std::vector<std::int64_t> timestamps;
      for (const FrameStats& f : summary.frames) timestamps.push_back(f.report.timestamp_ns);
      summary.kitti_frames_without_pose = write_kitti_trajectory(out / "CameraTrajectoryKITTI.txt", timestamps, camera);
      summary.kitti_trajectory = true;
    }
  } catch (const std::exception& e) {
    usage_error(e.what());
  }
  summary.keyframes = keyframes.size();
  summary.inertial_events = system.inertial_events();
  for (const auto& e : summary.inertial_events)
    if (e.kind != "waiting" || options.progress)
      std::cerr << progress.interrupt() << "orbgpu-slam: IMU " << e.kind << " at " << e.timestamp_ns << ": " << e.detail << '\n';
  const slam::LocalMappingTimes mapping = system.local_mapping_times();
  summary.mapped_keyframes = static_cast<std::size_t>(mapping.keyframes);
  summary.mean_local_mapping_ms = mapping.keyframes > 0 ? mapping.total_ms / mapping.keyframes : 0.0;
  summary.maps = system.maps();
  summary.loop_closing = system.loop_closing();
  summary.loops = system.loop_closing_stats();
  for (const slam::LoopEvent& e : summary.loops.events)
    if (e.accepted)
      std::cerr << progress.interrupt() << "orbgpu-slam: loop closed at frame " << e.frame << " (keyframe " << e.keyframe
                << " to keyframe " << e.loop_keyframe << ", " << e.inliers << " inliers)\n";
  if (options.gt && summary.kitti_trajectory) {
    evaluate_kitti_against_ground_truth(options.sequence, out / "CameraTrajectoryKITTI.txt", summary);
  } else if (options.gt) {
    evaluate_against_ground_truth(options.sequence, camera, context.imu.T_bc, summary);
  }
  if (!options.save_map.empty()) {
    const auto t0 = Clock::now();
    try {
      const slam::MapFileSummary m = system.save_map(options.save_map);
      summary.saved_map = RunSummary::MapFile{options.save_map, m.keyframes, m.points, m.bytes,
                                              std::chrono::duration<double>(Clock::now() - t0).count()};
    } catch (const std::exception& e) {
      usage_error(std::string("--save-map: ") + e.what());
    }
    std::cerr << "orbgpu-slam: saved " << summary.saved_map->keyframes << " keyframes and " << summary.saved_map->points
              << " map points to " << options.save_map << " (" << summary.saved_map->bytes << " bytes) in "
              << summary.saved_map->seconds << " s\n";
  }
  summary.final_map_keyframes = system.active_keyframes();
  summary.final_map_points = system.active_points();
  write_stats_json(out / "stats.json", options, summary);
  return summary;
}

}  // namespace orbgpu::tools
