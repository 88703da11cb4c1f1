// orbgpu-slam end to end on a short orbgpu-synth sequence: accuracy, determinism, bad input.
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "orbgpu/eval/evaluation.hpp"
#include "orbgpu/eval/ground_truth.hpp"
#include "orbgpu/eval/trajectory_file.hpp"
#include "slam_cli_support.hpp"

namespace {

namespace fs = std::filesystem;

using Result = orbgpu::test::CommandResult;
Result run(const std::string& command, const fs::path& log) { return orbgpu::test::run_command(command, log); }
std::string read_file(const fs::path& p) { return orbgpu::test::file_text(p); }
std::vector<std::string> lines(const fs::path& p) { return orbgpu::test::file_lines(p); }

class SlamCli : public ::testing::Test {
 protected:
  static constexpr int kFrames = 60;  // 3 s at 20 Hz
  static fs::path root_;
  static fs::path sequence_;

  static void SetUpTestSuite() {
    root_ = fs::temp_directory_path() / ("orbgpu_slam_cli_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_);
    sequence_ = root_ / "seq";
    const Result r = run(std::string(ORBGPU_SYNTH_EXE) + " --out '" + sequence_.string() +
                             "' --duration 3 --seed 2 --preset handheld --threads 2",
                         root_ / "synth.log");
    ASSERT_EQ(r.status, 0) << r.output;
  }
  static void TearDownTestSuite() {
    std::error_code ignored;
    fs::remove_all(root_, ignored);
  }

  static Result slam(const fs::path& sequence, const fs::path& out, const std::string& flags) {
    return run(std::string(ORBGPU_SLAM_EXE) + " '" + sequence.string() + "' --out '" + out.string() + "' --quiet " + flags,
               root_ / (out.filename().string() + ".log"));
  }

  static fs::path make_kitti_sequence(const std::string& name, int frames);

  // A copy of the first `frames` frames of the sequence (both cameras), ground truth included.
  static fs::path copy_sequence(const std::string& name, int frames) {
    const fs::path dst = root_ / name;
    fs::create_directories(dst / "mav0");
    fs::copy(sequence_ / "mav0" / "state_groundtruth_estimate0", dst / "mav0" / "state_groundtruth_estimate0",
             fs::copy_options::recursive);
    for (const char* cam : {"cam0", "cam1"}) {
      const fs::path src = sequence_ / "mav0" / cam;
      fs::create_directories(dst / "mav0" / cam / "data");
      fs::copy_file(src / "sensor.yaml", dst / "mav0" / cam / "sensor.yaml");
      const auto csv = lines(src / "data.csv");
      std::ofstream out(dst / "mav0" / cam / "data.csv");
      out << csv[0] << '\n';
      for (int i = 1; i <= frames; ++i) {
        out << csv[static_cast<std::size_t>(i)] << '\n';
        const std::string file = csv[static_cast<std::size_t>(i)].substr(csv[static_cast<std::size_t>(i)].find(',') + 1);
        fs::copy_file(src / "data" / file, dst / "mav0" / cam / "data" / file);
      }
    }
    return dst;
  }
};

fs::path SlamCli::root_;
fs::path SlamCli::sequence_;

using orbgpu::test::ate_rmse;

TEST_F(SlamCli, SequentialRunTracksEveryFrameWithinTheAteBound) {
  const fs::path out = root_ / "ref_a";
  // Stereo mode: its world is the first frame's camera (stereo-inertial's is gravity-aligned).
  const Result r = slam(sequence_, out, "--mode stereo --backend reference --sequential --gt");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("ATE RMSE"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("0 lost"), std::string::npos) << r.output;
  EXPECT_EQ(lines(out / "CameraTrajectory.txt").size(), static_cast<std::size_t>(kFrames));
  EXPECT_GE(lines(out / "KeyFrameTrajectory.txt").size(), 2u);
  EXPECT_LT(ate_rmse(sequence_, out / "CameraTrajectory.txt"), 0.03);
  const std::string stats = read_file(out / "stats.json");
  EXPECT_NE(stats.find("\"tracking_ms\""), std::string::npos);
  EXPECT_NE(stats.find("\"ate_rmse_m\""), std::string::npos);
  // The first line is the first frame at the origin of the world.
  EXPECT_EQ(lines(out / "CameraTrajectory.txt")[0].find(" 0.000000000 0.000000000 0.000000000 0.000000000 0.000000000 0.000000000 1.000000000"),
            lines(out / "CameraTrajectory.txt")[0].find(' '));
}

TEST_F(SlamCli, SequentialRunsAreByteIdenticalRunToRunAndAcrossBackends) {
  const fs::path a = root_ / "det_a", b = root_ / "det_b", p = root_ / "det_portable";
  ASSERT_EQ(slam(sequence_, a, "--backend reference --sequential").status, 0);
  ASSERT_EQ(slam(sequence_, b, "--backend reference --sequential").status, 0);
  ASSERT_EQ(slam(sequence_, p, "--backend portable --sequential").status, 0);
  for (const char* f : {"CameraTrajectory.txt", "KeyFrameTrajectory.txt"}) {
    const std::string ref = read_file(a / f);
    ASSERT_FALSE(ref.empty());
    EXPECT_EQ(ref, read_file(b / f)) << f << " differs run to run";
    EXPECT_EQ(ref, read_file(p / f)) << f << " differs between Reference and Portable";
  }
}

TEST_F(SlamCli, ThreadedLocalMappingTracksTheSequence) {
  const fs::path out = root_ / "threaded";
  const Result r = slam(sequence_, out, "--backend reference");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(lines(out / "CameraTrajectory.txt").size(), static_cast<std::size_t>(kFrames));
  EXPECT_LT(ate_rmse(sequence_, out / "CameraTrajectory.txt"), 0.03);
  // Local mapping runs in its own thread and is timed there: the summary says how long it took
  // per keyframe, not 0.
  const nlohmann::json stats = nlohmann::json::parse(read_file(out / "stats.json"));
  EXPECT_GT(stats["summary"]["mean_local_mapping_ms"].get<double>(), 0.0);
  EXPECT_EQ(r.output.find(" 0.00 ms local mapping"), std::string::npos) << r.output;
}

// stats.json splits a frame's feature time into the left extraction, the right extraction and
// stereo matching (host backends), and times loop closing per keyframe in sequential mode; the
// stages are disjoint parts of the run's wall time.
TEST_F(SlamCli, StatsSplitTheStageTimesConsistently) {
  const fs::path out = root_ / "stage_times";
  ASSERT_EQ(slam(sequence_, out, "--mode stereo --backend reference --sequential").status, 0);
  const nlohmann::json stats = nlohmann::json::parse(read_file(out / "stats.json"));
  double stages_ms = 0;
  int keyframes = 0;
  for (const auto& f : stats["frames"]) {
    ASSERT_NE(f["state"], "skipped");
    for (const char* key : {"left_extraction_ms", "right_extraction_ms", "stereo_matching_ms", "loop_closing_ms"})
      ASSERT_TRUE(f.contains(key) && f[key].is_number()) << key << " missing at frame " << f["index"];
    const double left = f["left_extraction_ms"], right = f["right_extraction_ms"], matching = f["stereo_matching_ms"];
    const double features = f["features_ms"];
    EXPECT_GT(left, 0.0);
    EXPECT_GT(right, 0.0);
    EXPECT_GT(matching, 0.0);
    EXPECT_LE(left + right + matching, features) << "frame " << f["index"];
    const double closing = f["loop_closing_ms"];
    if (f["keyframe"].get<bool>()) {
      ++keyframes;
      EXPECT_GT(f["local_mapping_ms"].get<double>(), 0.0) << "frame " << f["index"];
      if (stats["summary"]["loop_closing"].get<bool>()) EXPECT_GT(closing, 0.0) << "frame " << f["index"];
    } else {
      EXPECT_EQ(closing, 0.0) << "frame " << f["index"];
    }
    stages_ms += features + f["tracking_ms"].get<double>() + f["local_mapping_ms"].get<double>() + closing;
  }
  EXPECT_GE(keyframes, 2);
  EXPECT_LE(stages_ms, 1000.0 * stats["summary"]["wall_s"].get<double>());

  // Threaded, the closer runs on its own thread: no per-frame loop closing time.
  const fs::path threaded = root_ / "stage_times_threaded";
  ASSERT_EQ(slam(sequence_, threaded, "--mode stereo --backend portable").status, 0);
  for (const auto& f : nlohmann::json::parse(read_file(threaded / "stats.json"))["frames"]) {
    EXPECT_EQ(f["loop_closing_ms"].get<double>(), 0.0);
    EXPECT_LE(f["left_extraction_ms"].get<double>() + f["right_extraction_ms"].get<double>() +
                  f["stereo_matching_ms"].get<double>(),
              f["features_ms"].get<double>());
  }
}

TEST_F(SlamCli, EmptyCam0ListIsAnErrorNamingCam0) {
  const fs::path seq = copy_sequence("empty_cam0", 3);
  const fs::path csv = seq / "mav0" / "cam0" / "data.csv";
  const std::string header = lines(csv)[0];
  std::ofstream(csv) << header << "\n";
  const Result r = slam(seq, root_ / "empty_cam0_out", "");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find(csv.string()), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("lists no frames"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("cam1"), std::string::npos) << r.output;
}

TEST_F(SlamCli, MissingImageIsASkippedFrame) {
  const fs::path seq = copy_sequence("missing", 20);
  const auto csv = lines(seq / "mav0" / "cam0" / "data.csv");
  const std::string file = csv[11].substr(csv[11].find(',') + 1);  // frame 10
  fs::remove(seq / "mav0" / "cam0" / "data" / file);
  const fs::path out = root_ / "missing_out";
  const Result r = slam(seq, out, "--sequential");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("frame 10 skipped"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("1 skipped"), std::string::npos) << r.output;
  EXPECT_EQ(lines(out / "CameraTrajectory.txt").size(), 19u);
  EXPECT_NE(read_file(out / "stats.json").find("\"skipped\""), std::string::npos);
}

TEST_F(SlamCli, UnequalLeftRightTimestampsSkipTheFrame) {
  const fs::path seq = copy_sequence("unequal", 20);
  const fs::path csv_path = seq / "mav0" / "cam1" / "data.csv";
  auto csv = lines(csv_path);
  const std::string ts = csv[6].substr(0, csv[6].find(','));
  csv[6] = std::to_string(std::stoll(ts) + 1000) + csv[6].substr(csv[6].find(','));  // frame 5, 1 us late
  std::ofstream(csv_path) << [&] {
    std::string s;
    for (const auto& l : csv) s += l + "\n";
    return s;
  }();
  const fs::path out = root_ / "unequal_out";
  const Result r = slam(seq, out, "--sequential");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("cam0 frame " + ts + " has no cam1 frame"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("20 frames (19 tracked, 0 carried by the IMU, 0 lost, 0 relocalizing, 1 skipped"), std::string::npos)
      << r.output;
  EXPECT_EQ(lines(out / "CameraTrajectory.txt").size(), 19u);
}

// A right image missing from cam1's list: the frame is counted skipped in the summary and marked
// in stats.json, where frames keep their cam0 numbers.
TEST_F(SlamCli, MissingRightImageIsCountedAndMarkedSkipped) {
  const fs::path seq = copy_sequence("no_right", 12);
  const fs::path csv_path = seq / "mav0" / "cam1" / "data.csv";
  auto csv = lines(csv_path);
  const std::string ts = csv[8].substr(0, csv[8].find(','));  // frame 7
  csv.erase(csv.begin() + 8);
  std::ofstream(csv_path) << [&] {
    std::string s;
    for (const auto& l : csv) s += l + "\n";
    return s;
  }();
  const fs::path out = root_ / "no_right_out";
  const Result r = slam(seq, out, "--sequential");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("12 frames (11 tracked, 0 carried by the IMU, 0 lost, 0 relocalizing, 1 skipped, 0 not initialized)"), std::string::npos)
      << r.output;
  const nlohmann::json stats = nlohmann::json::parse(read_file(out / "stats.json"));
  ASSERT_EQ(stats["frames"].size(), 12u);
  const nlohmann::json& frame = stats["frames"][7];
  EXPECT_EQ(frame["index"], 7);
  EXPECT_EQ(std::to_string(frame["timestamp"].get<std::int64_t>()), ts);
  EXPECT_EQ(frame["state"], "skipped");
  EXPECT_EQ(frame["reason"], "no cam1 image with the same timestamp");
  EXPECT_EQ(stats["frames"][8]["state"], "ok");
  EXPECT_EQ(stats["summary"]["skipped"], 1);
  EXPECT_EQ(stats["summary"]["tracked"], 11);
  EXPECT_EQ(lines(out / "CameraTrajectory.txt").size(), 11u);
}

// A truncated PNG: one warning in orbgpu-slam's words naming the file, nothing from libpng.
TEST_F(SlamCli, CorruptPngIsOneWarningInTheToolsWords) {
  const fs::path seq = copy_sequence("corrupt_png", 12);
  const auto csv = lines(seq / "mav0" / "cam1" / "data.csv");
  const fs::path image = seq / "mav0" / "cam1" / "data" / csv[6].substr(csv[6].find(',') + 1);  // frame 5
  const std::string bytes = read_file(image);
  std::ofstream(image, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  const fs::path out = root_ / "corrupt_png_out";
  const Result r = slam(seq, out, "--sequential");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(r.output.find("libpng"), std::string::npos) << r.output;
  const std::string warning = "orbgpu-slam: warning: frame 5 skipped: " + image.string() + ": corrupt PNG at byte ";
  const std::size_t at = r.output.find(warning);
  EXPECT_NE(at, std::string::npos) << r.output;
  EXPECT_EQ(r.output.find(image.string(), at + warning.size()), std::string::npos) << "named twice:\n" << r.output;
  EXPECT_NE(r.output.find("1 skipped"), std::string::npos) << r.output;
}

// Fisheye calibrations (TUM-VI, some EuRoC-format rigs) are refused, not read as radial-tangential.
TEST_F(SlamCli, EquidistantCameraIsAnErrorNamingFileAndModel) {
  const fs::path seq = copy_sequence("fisheye", 3);
  const fs::path yaml = seq / "mav0" / "cam0" / "sensor.yaml";
  std::string text = read_file(yaml);
  const std::string from = "distortion_model: radial-tangential";
  ASSERT_NE(text.find(from), std::string::npos);
  text.replace(text.find(from), from.size(), "distortion_model: equidistant");
  std::ofstream(yaml) << text;
  const Result r = slam(seq, root_ / "fisheye_out", "");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find(yaml.string() + ":"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("distortion_model 'equidistant' is not supported"), std::string::npos) << r.output;
}

// Without a terminal (a log), progress is a plain line every 10 % of the frames.
TEST_F(SlamCli, ProgressIsLoggedAtIntervalsWithoutATerminal) {
  const fs::path seq = copy_sequence("progress", 10);
  const Result r = run(std::string(ORBGPU_SLAM_EXE) + " '" + seq.string() + "' --out '" + (root_ / "progress_out").string() +
                           "' --sequential",
                       root_ / "progress.log");
  ASSERT_EQ(r.status, 0) << r.output;
  for (int k = 1; k <= 10; ++k) {
    const std::string line = "orbgpu-slam: frame " + std::to_string(k) + "/10 (" + std::to_string(10 * k) + " %): ok";
    EXPECT_NE(r.output.find(line), std::string::npos) << line << "\n" << r.output;
  }
  EXPECT_EQ(r.output.find('\r'), std::string::npos) << "a terminal bar in a log";
  EXPECT_EQ(slam(seq, root_ / "progress_quiet", "--sequential").output.find("orbgpu-slam: frame "), std::string::npos);
}

TEST_F(SlamCli, BlankFrameIsReportedLostAndTheNextFrameRelocalizes) {
  const fs::path seq = copy_sequence("blank", 20);
  for (const char* cam : {"cam0", "cam1"}) {
    const auto csv = lines(seq / "mav0" / cam / "data.csv");
    const std::string file = csv[11].substr(csv[11].find(',') + 1);  // frame 10
    ASSERT_TRUE(cv::imwrite((seq / "mav0" / cam / "data" / file).string(), cv::Mat(480, 752, CV_8U, cv::Scalar(0))));
  }
  const fs::path out = root_ / "blank_out";
  const Result r = slam(seq, out, "--sequential");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("tracking lost at frame 10"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("relocalized at frame 11 in the same map"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("new map"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("1 lost, 0 relocalizing"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("1 map(s)"), std::string::npos) << r.output;
  EXPECT_EQ(lines(out / "CameraTrajectory.txt").size(), 19u);  // the lost frame has no pose
  EXPECT_NE(read_file(out / "stats.json").find("\"state\": \"lost\""), std::string::npos);
}

TEST_F(SlamCli, UnrectifiedCalibrationIsRectifiedWithOpenCv) {
  // A slight distortion in cam1's calibration makes the pair "not rectified": the reader then
  // computes the rectification maps (an almost exact identity here) and tracking still works.
  const fs::path seq = copy_sequence("distorted", 20);
  const fs::path yaml = seq / "mav0" / "cam1" / "sensor.yaml";
  std::string text = read_file(yaml);
  const std::string from = "distortion_coefficients: [0, 0, 0, 0]";
  ASSERT_NE(text.find(from), std::string::npos);
  text.replace(text.find(from), from.size(), "distortion_coefficients: [1e-7, 0, 0, 0]");
  std::ofstream(yaml) << text;
  const fs::path out = root_ / "distorted_out";
  const Result r = slam(seq, out, "--sequential --gt");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("20 tracked"), std::string::npos) << r.output;
  const std::string stats = read_file(out / "stats.json");
  EXPECT_NE(stats.find("\"rectified_here\": true"), std::string::npos) << stats.substr(0, 600);
  EXPECT_LT(ate_rmse(seq, out / "CameraTrajectory.txt"), 0.03);
}

TEST_F(SlamCli, SettingsFileSetsExtractorAndCloseDepth) {
  const fs::path seq = copy_sequence("settings", 10);
  const fs::path yaml = root_ / "orbslam3.yaml";
  std::ofstream(yaml) << "%YAML:1.0\nORBextractor.nFeatures: 900\nStereo.ThDepth: 40.0\nCamera.fps: 20\n";
  const fs::path out = root_ / "settings_out";
  const Result r = slam(seq, out, "--sequential --settings '" + yaml.string() + "'");
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string stats = read_file(out / "stats.json");
  EXPECT_NE(stats.find("\"nfeatures\": 900"), std::string::npos) << stats.substr(0, 600);
  EXPECT_NE(stats.find("\"th_depth_baselines\": 40.0"), std::string::npos) << stats.substr(0, 600);
  EXPECT_EQ(slam(seq, root_ / "settings_bad", "--settings '" + (root_ / "none.yaml").string() + "'").status, 2);
}

TEST_F(SlamCli, CameraWithoutCalibrationIsAnError) {
  const fs::path seq = copy_sequence("uncalibrated", 3);
  fs::remove(seq / "mav0" / "cam1" / "sensor.yaml");
  const Result r = slam(seq, root_ / "uncalibrated_out", "");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("cam1"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("calibration"), std::string::npos) << r.output;
}

TEST_F(SlamCli, BadUsageAndUnreadableInputExitWithTwo) {
  EXPECT_EQ(slam(root_ / "does_not_exist", root_ / "x_out", "").status, 2);
  EXPECT_EQ(run(std::string(ORBGPU_SLAM_EXE) + " '" + sequence_.string() + "'", root_ / "noout.log").status, 2);
  EXPECT_EQ(slam(sequence_, root_ / "y_out", "--backend nonsense").status, 2);
}

// A KITTI odometry folder made of the first `frames` synthetic frames: image_0/, image_1/,
// calib.txt (P0, P1), times.txt and poses.txt, the ground truth of cam0 in KITTI's format (cam0
// in the frame of the first cam0) computed from the sequence's body ground truth and T_BS.
fs::path SlamCli::make_kitti_sequence(const std::string& name, int frames) {
  using namespace orbgpu::eval;
  const fs::path kitti = root_ / name;
  fs::create_directories(kitti / "image_0");
  fs::create_directories(kitti / "image_1");
  std::ofstream times(kitti / "times.txt");
  const Trajectory body = read_ground_truth(sequence_).file.trajectory;
  const Pose body_from_cam0 = read_body_from_camera(sequence_ / "mav0");
  Trajectory cam0;  // frame-indexed
  for (int cam = 0; cam < 2; ++cam) {
    const auto csv = lines(sequence_ / "mav0" / ("cam" + std::to_string(cam)) / "data.csv");
    for (int i = 0; i < frames; ++i) {
      const std::string& line = csv[static_cast<std::size_t>(i + 1)];
      char file[16];
      std::snprintf(file, sizeof(file), "%06d.png", i);
      fs::copy_file(sequence_ / "mav0" / ("cam" + std::to_string(cam)) / "data" / line.substr(line.find(',') + 1),
                    kitti / ("image_" + std::to_string(cam)) / file);
      if (cam != 0) continue;
      times << i * 0.05 << '\n';
      const double t = static_cast<double>(std::stoll(line.substr(0, line.find(',')))) / 1e9;
      std::size_t g = 0;
      while (g + 1 < body.size() && std::abs(body.timestamps[g + 1] - t) < std::abs(body.timestamps[g] - t)) ++g;
      EXPECT_LT(std::abs(body.timestamps[g] - t), 1e-6) << "no ground-truth pose at frame " << i;
      cam0.poses.push_back(body.poses[g] * body_from_cam0);
    }
  }
  times.close();
  const Pose first_inverse = cam0.poses.front().inverse();
  for (Pose& pose : cam0.poses) pose = first_inverse * pose;
  write_kitti(kitti / "poses.txt", cam0);
  // The synthetic rig: fx = fy = 458, (cx, cy) = (367, 248), baseline 0.11 m.
  std::ofstream(kitti / "calib.txt") << "P0: 458 0 367 0 0 458 248 0 0 0 1 0\n"
                                        "P1: 458 0 367 -50.38 0 458 248 0 0 0 1 0\n";
  return kitti;
}

// KITTI in and out: orbgpu-slam reads the layout, writes KITTI poses (a line per frame of
// times.txt, the same poses as the TUM file), scores them with --gt, and orbgpu-eval takes them
// with KITTI's ground truth for the ATE and t_rel / r_rel.
TEST_F(SlamCli, KittiChainFromSequenceToTRel) {
  using namespace orbgpu::eval;
  constexpr int kKittiFrames = 30;
  const fs::path kitti = make_kitti_sequence("kitti_chain", kKittiFrames);
  const fs::path out = root_ / "kitti_chain_out";
  const Result r = slam(kitti, out, "--sequential --gt");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find(std::to_string(kKittiFrames) + " tracked"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("KITTI poses in " + out.string() + "/CameraTrajectoryKITTI.txt, one line per frame (0 without"),
            std::string::npos) << r.output;
  EXPECT_NE(r.output.find("ATE RMSE"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("KITTI t_rel / r_rel n/a"), std::string::npos) << r.output;  // a few metres only

  const TrajectoryFile poses = read_trajectory_file(out / "CameraTrajectoryKITTI.txt");
  ASSERT_EQ(poses.format, TrajectoryFormat::kitti);
  ASSERT_EQ(poses.trajectory.size(), static_cast<std::size_t>(kKittiFrames));
  const auto tum_lines = lines(out / "CameraTrajectory.txt");
  ASSERT_EQ(tum_lines.size(), static_cast<std::size_t>(kKittiFrames));
  EXPECT_EQ(tum_lines[1].substr(0, tum_lines[1].find(' ')), "50000000");  // 0.05 s in nanoseconds
  const TrajectoryFile tum = read_trajectory_file(out / "CameraTrajectory.txt");
  for (std::size_t k = 0; k < tum.trajectory.size(); ++k) {
    EXPECT_LT((poses.trajectory.poses[k].t - tum.trajectory.poses[k].t).norm(), 1e-8) << k;
    EXPECT_LT(rotation_angle(poses.trajectory.poses[k].R.transpose() * tum.trajectory.poses[k].R), 1e-8) << k;
  }
  EXPECT_TRUE(poses.trajectory.poses[0].matrix().isApprox(Pose::identity().matrix(), 1e-12));  // cam0 of the first frame

  // orbgpu-eval with windows scaled to the path length (the devkit's 100..800 m are too long).
  const Trajectory gt = read_trajectory_file(kitti / "poses.txt").trajectory;
  double length = 0;
  for (std::size_t k = 1; k < gt.size(); ++k) length += (gt.poses[k].t - gt.poses[k - 1].t).norm();
  ASSERT_GT(length, 0.2);
  const std::string windows = std::to_string(length / 4) + ":" + std::to_string(length / 2);
  const fs::path json_file = root_ / "kitti_chain.json";
  const Result e = run(std::string(ORBGPU_EVAL_EXE) + " '" + (kitti / "poses.txt").string() + "' '" +
                           (out / "CameraTrajectoryKITTI.txt").string() + "' --kitti-windows " + windows +
                           " --json '" + json_file.string() + "'",
                       root_ / "kitti_chain_eval.log");
  ASSERT_EQ(e.status, 0) << e.output;
  const nlohmann::json report = nlohmann::json::parse(read_file(json_file));
  const nlohmann::json& estimate = report["estimates"][0];
  EXPECT_EQ(estimate["matched"], kKittiFrames);
  EXPECT_LT(estimate["ate"]["rmse"].get<double>(), 0.03);
  ASSERT_TRUE(estimate["kitti"]["t_rel"].is_number()) << estimate.dump();
  // Windows of a few centimetres and an ATE of millimetres give a few percent; an estimate that
  // stands still gives 100 %.
  EXPECT_LT(estimate["kitti"]["t_rel"].get<double>(), 20.0) << estimate.dump() << " length " << length;
  // The tool's own --gt figure is the one orbgpu-eval computes on the files it wrote.
  const std::string ate_text = r.output.substr(r.output.find("ATE RMSE ") + 9);
  EXPECT_NEAR(std::stod(ate_text), estimate["ate"]["rmse"].get<double>(), 5e-5) << ate_text;
}

// A frame without a pose keeps its line in the KITTI file: it repeats the pose before it.
TEST_F(SlamCli, KittiFrameWithoutPoseRepeatsThePoseBeforeIt) {
  const fs::path kitti = make_kitti_sequence("kitti_gap", 14);
  fs::remove(kitti / "image_1" / "000010.png");
  const fs::path out = root_ / "kitti_gap_out";
  const Result r = slam(kitti, out, "--sequential");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("frame 10 skipped"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("(1 without a pose repeat the pose before them)"), std::string::npos) << r.output;
  const auto kitti_lines = lines(out / "CameraTrajectoryKITTI.txt");
  ASSERT_EQ(kitti_lines.size(), 14u);
  EXPECT_EQ(kitti_lines[10], kitti_lines[9]);
  EXPECT_NE(kitti_lines[11], kitti_lines[10]);
  EXPECT_EQ(lines(out / "CameraTrajectory.txt").size(), 13u);
}

}  // namespace
