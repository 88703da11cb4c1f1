// orbgpu-slam relocalization end to end: black frames in a stereo orbgpu-synth sequence lose the
// track, which resumes in the same map when the images return (also through the CNN retriever's
// candidates with --place-recognition cnn); deterministic; a timeout falls back to a new map; a
// bad vocabulary file is a usage error.
#include <unistd.h>

#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "orbgpu/eval/evaluation.hpp"
#include "orbgpu/eval/ground_truth.hpp"
#include "orbgpu/eval/trajectory_file.hpp"
#include "slam_cli_support.hpp"
#include "tiny_vpr_model.hpp"

namespace {

namespace fs = std::filesystem;
using orbgpu::test::CommandResult;
using orbgpu::test::file_lines;
using orbgpu::test::file_text;
using orbgpu::test::run_command;

constexpr int kFrames = 80;      // 4 s at 20 Hz
constexpr int kFirstBlack = 40;  // frames kFirstBlack .. kFirstBlack + kBlack - 1 are black
constexpr int kBlack = 5;

class SlamRelocalizationCli : public ::testing::Test {
 protected:
  static fs::path root_;
  static fs::path sequence_;
  static fs::path model_;

  static void SetUpTestSuite() {
    root_ = fs::temp_directory_path() / ("orbgpu_slam_reloc_cli_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_);
    sequence_ = root_ / "seq";
    model_ = root_ / "thumbnail.orbnet";
    orbgpu::slam::testing::write_thumbnail_vpr_model(model_);
    const CommandResult r = run_command(std::string(ORBGPU_SYNTH_EXE) + " --out '" + sequence_.string() +
                                            "' --duration 4 --seed 2 --preset handheld --threads 2",
                                        root_ / "synth.log");
    ASSERT_EQ(r.status, 0) << r.output;
    for (const char* cam : {"cam0", "cam1"}) {
      const auto csv = file_lines(sequence_ / "mav0" / cam / "data.csv");
      ASSERT_EQ(csv.size(), static_cast<std::size_t>(kFrames + 1));
      for (int i = kFirstBlack; i < kFirstBlack + kBlack; ++i) {
        const std::string& row = csv[static_cast<std::size_t>(i + 1)];
        const fs::path image = sequence_ / "mav0" / cam / "data" / row.substr(row.find(',') + 1);
        ASSERT_TRUE(cv::imwrite(image.string(), cv::Mat(480, 752, CV_8U, cv::Scalar(0))));
      }
    }
  }
  static void TearDownTestSuite() {
    std::error_code ignored;
    fs::remove_all(root_, ignored);
  }

  static CommandResult slam(const std::string& name, const std::string& flags) {
    return run_command(std::string(ORBGPU_SLAM_EXE) + " '" + sequence_.string() + "' --out '" + (root_ / name).string() +
                           "' --quiet --mode stereo " + flags,
                       root_ / (name + ".log"));
  }
  static nlohmann::json stats(const std::string& name) { return nlohmann::json::parse(file_text(root_ / name / "stats.json")); }
};

fs::path SlamRelocalizationCli::root_;
fs::path SlamRelocalizationCli::sequence_;
fs::path SlamRelocalizationCli::model_;

// The first frame after the black ones that was relocalized, -1 when none was.
int relocalized_frame(const nlohmann::json& frames) {
  for (int i = kFirstBlack + kBlack; i < static_cast<int>(frames.size()); ++i)
    if (frames[static_cast<std::size_t>(i)]["relocalized"].get<bool>()) return i;
  return -1;
}

TEST_F(SlamRelocalizationCli, TrackResumesInTheSameMapAfterBlackFrames) {
  const CommandResult r = slam("reloc", "--sequential --gt");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("tracking lost at frame " + std::to_string(kFirstBlack)), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("new map"), std::string::npos) << r.output;
  const nlohmann::json s = stats("reloc");
  EXPECT_EQ(s["summary"]["maps"], 1);
  const auto& frames = s["frames"];
  ASSERT_EQ(frames.size(), static_cast<std::size_t>(kFrames));
  for (int i = 1; i < kFrames; ++i) EXPECT_FALSE(frames[static_cast<std::size_t>(i)]["new_map"].get<bool>()) << i;
  for (int i = 0; i < kFirstBlack; ++i) EXPECT_EQ(frames[static_cast<std::size_t>(i)]["state"], "ok") << i;
  EXPECT_EQ(frames[kFirstBlack]["state"], "lost");
  for (int i = kFirstBlack + 1; i < kFirstBlack + kBlack; ++i)
    EXPECT_EQ(frames[static_cast<std::size_t>(i)]["state"], "relocalizing") << i;
  // Relocalized within 5 frames of the images returning, then tracked to the end.
  int relocalized_at = -1;
  for (int i = kFirstBlack + kBlack; i < kFrames && relocalized_at < 0; ++i)
    if (frames[static_cast<std::size_t>(i)]["relocalized"].get<bool>()) relocalized_at = i;
  ASSERT_GE(relocalized_at, kFirstBlack + kBlack) << r.output;
  EXPECT_LT(relocalized_at, kFirstBlack + kBlack + 5);
  EXPECT_NE(r.output.find("relocalized at frame " + std::to_string(relocalized_at)), std::string::npos) << r.output;
  for (int i = kFirstBlack + kBlack; i < relocalized_at; ++i)
    EXPECT_EQ(frames[static_cast<std::size_t>(i)]["state"], "relocalizing") << i;
  for (int i = relocalized_at; i < kFrames; ++i) EXPECT_EQ(frames[static_cast<std::size_t>(i)]["state"], "ok") << i;
  const auto relocalizing = static_cast<std::size_t>(relocalized_at - kFirstBlack - 1);
  EXPECT_EQ(s["summary"]["relocalizing"], relocalizing);
  EXPECT_EQ(s["summary"]["relocalizations"], 1);
  EXPECT_EQ(s["summary"]["lost"], 1);
  // Frames without a pose are left out of the trajectory; the relocalized poses are in the first
  // map's frame, so one alignment fits the whole run.
  EXPECT_EQ(file_lines(root_ / "reloc" / "CameraTrajectory.txt").size(), static_cast<std::size_t>(kFrames) - 1 - relocalizing);
  using namespace orbgpu::eval;
  const GroundTruth gt = read_ground_truth(sequence_);
  const TrajectoryFile est = read_trajectory_file(root_ / "reloc" / "CameraTrajectory.txt");
  const Trajectory body = camera_to_body(est.trajectory, read_body_from_camera(sequence_ / "mav0"));
  EXPECT_LT(evaluate(gt.file.trajectory, body, EvaluationSettings{}).ate.rmse, 0.05);
}

// --place-recognition cnn: each lost frame with features (the black ones have none) asks the
// retriever with its descriptor, and the retriever's candidates, tried before BoW's, place the
// track in the same map again. The thumbnail model: the contrast model's cosines between views
// this far apart are far below the gate's threshold, so the retriever would offer nothing.
TEST_F(SlamRelocalizationCli, CnnPlaceRecognitionRelocalizesThroughTheRetrieverInTheSameMap) {
  const CommandResult r = slam("cnn", "--sequential --gt --place-recognition cnn --vpr-model '" + model_.string() + "'");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(r.output.find("new map"), std::string::npos) << r.output;
  const nlohmann::json s = stats("cnn");
  EXPECT_EQ(s["summary"]["maps"], 1);
  EXPECT_EQ(s["summary"]["relocalizations"], 1);
  const auto& frames = s["frames"];
  ASSERT_EQ(frames.size(), static_cast<std::size_t>(kFrames));
  EXPECT_EQ(frames[kFirstBlack]["state"], "lost");
  const int relocalized_at = relocalized_frame(frames);
  ASSERT_GE(relocalized_at, kFirstBlack + kBlack) << r.output;
  EXPECT_LT(relocalized_at, kFirstBlack + kBlack + 5);
  for (int i = relocalized_at; i < kFrames; ++i) {
    EXPECT_EQ(frames[static_cast<std::size_t>(i)]["state"], "ok") << i;
    EXPECT_FALSE(frames[static_cast<std::size_t>(i)]["new_map"].get<bool>()) << i;
  }
  const nlohmann::json& p = s["place_recognition"];
  EXPECT_EQ(p["method"], "cnn");
  EXPECT_GE(p["keyframes_described"].get<int>(), 2);
  EXPECT_EQ(p["relocalization_queries"].get<int>(), relocalized_at - (kFirstBlack + kBlack) + 1);
  EXPECT_GE(p["relocalization_candidates"].get<int>(), 1) << "the retriever offered no keyframe";
  EXPECT_EQ(p["descriptor_errors"].get<int>(), 0);
  using namespace orbgpu::eval;
  const GroundTruth gt = read_ground_truth(sequence_);
  const TrajectoryFile est = read_trajectory_file(root_ / "cnn" / "CameraTrajectory.txt");
  const Trajectory body = camera_to_body(est.trajectory, read_body_from_camera(sequence_ / "mav0"));
  EXPECT_LT(evaluate(gt.file.trajectory, body, EvaluationSettings{}).ate.rmse, 0.05);
}

TEST_F(SlamRelocalizationCli, SequentialRunsAreByteIdenticalRunToRunAndAcrossBackends) {
  for (const char* name : {"det_a", "det_b"}) ASSERT_EQ(slam(name, "--sequential").status, 0) << name;
  ASSERT_EQ(slam("det_portable", "--sequential --backend portable").status, 0);
  const std::string a = file_text(root_ / "det_a" / "CameraTrajectory.txt");
  ASSERT_FALSE(a.empty());
  EXPECT_EQ(a, file_text(root_ / "det_b" / "CameraTrajectory.txt"));
  EXPECT_EQ(a, file_text(root_ / "det_portable" / "CameraTrajectory.txt"));
  EXPECT_EQ(file_text(root_ / "det_a" / "KeyFrameTrajectory.txt"), file_text(root_ / "det_portable" / "KeyFrameTrajectory.txt"));
  EXPECT_EQ(stats("det_a")["summary"]["relocalizations"], 1);
}

TEST_F(SlamRelocalizationCli, StereoInertialRelocalizesOnceTheImuGivesUp) {
  const CommandResult r = run_command(std::string(ORBGPU_SLAM_EXE) + " '" + sequence_.string() + "' --out '" +
                                          (root_ / "si").string() + "' --quiet --mode stereo-inertial --sequential --recently-lost 0.1",
                                      root_ / "si.log");
  ASSERT_EQ(r.status, 0) << r.output;
  const nlohmann::json s = stats("si");
  EXPECT_EQ(s["summary"]["maps"], 1);
  EXPECT_EQ(s["summary"]["relocalizations"], 1);
  const auto& frames = s["frames"];
  ASSERT_TRUE(frames[kFirstBlack - 1]["imu_initialized"].get<bool>()) << r.output;
  // The IMU carries the black frames for 0.1 s, then relocalization takes over.
  EXPECT_EQ(frames[kFirstBlack]["state"], "recently_lost");
  EXPECT_EQ(frames[kFirstBlack + 1]["state"], "recently_lost");
  EXPECT_EQ(frames[kFirstBlack + 2]["state"], "lost");
  int relocalized_at = -1;
  for (int i = kFirstBlack + kBlack; i < kFrames && relocalized_at < 0; ++i)
    if (frames[static_cast<std::size_t>(i)]["relocalized"].get<bool>()) relocalized_at = i;
  ASSERT_GE(relocalized_at, kFirstBlack + kBlack) << r.output;
  EXPECT_LT(relocalized_at, kFirstBlack + kBlack + 5);
  // From the second tracked frame on, the navigation state (velocity) is estimated again.
  for (int i = relocalized_at; i < kFrames; ++i) EXPECT_EQ(frames[static_cast<std::size_t>(i)]["state"], "ok") << i;
  EXPECT_FALSE(frames[static_cast<std::size_t>(relocalized_at)].contains("velocity"));
  for (int i = relocalized_at + 1; i < kFrames; ++i)
    EXPECT_TRUE(frames[static_cast<std::size_t>(i)].contains("velocity")) << i;
}

TEST_F(SlamRelocalizationCli, TimeoutStartsANewMap) {
  const CommandResult r = slam("timeout", "--sequential --relocalization-timeout 0.12 --max-frames 60");
  ASSERT_EQ(r.status, 0) << r.output;
  const nlohmann::json s = stats("timeout");
  EXPECT_EQ(s["summary"]["maps"], 2);
  EXPECT_EQ(s["summary"]["relocalizations"], 0);
  // Lost at the first black frame, relocalizing for 0.12 s (two frames at 20 Hz), then given up.
  const auto& frames = s["frames"];
  EXPECT_EQ(frames[kFirstBlack]["state"], "lost");
  EXPECT_EQ(frames[kFirstBlack + 1]["state"], "relocalizing");
  EXPECT_EQ(frames[kFirstBlack + 2]["state"], "relocalizing");
  EXPECT_EQ(frames[kFirstBlack + 3]["state"], "lost");
  EXPECT_NE(r.output.find("not relocalized in time"), std::string::npos) << r.output;
}

TEST_F(SlamRelocalizationCli, MissingOrCorruptVocabularyIsAUsageError) {
  const CommandResult missing = slam("missing_vocab", "--vocabulary '" + (root_ / "nothing.bin").string() + "'");
  EXPECT_EQ(missing.status, 2) << missing.output;
  EXPECT_NE(missing.output.find("nothing.bin"), std::string::npos) << missing.output;
  {
    std::ofstream corrupt(root_ / "corrupt.bin", std::ios::binary);
    corrupt << "not a vocabulary";
  }
  const CommandResult corrupt = slam("corrupt_vocab", "--vocabulary '" + (root_ / "corrupt.bin").string() + "'");
  EXPECT_EQ(corrupt.status, 2) << corrupt.output;
  EXPECT_NE(corrupt.output.find("corrupt.bin"), std::string::npos) << corrupt.output;
  EXPECT_FALSE(fs::exists(root_ / "corrupt_vocab" / "stats.json"));
}

}  // namespace
