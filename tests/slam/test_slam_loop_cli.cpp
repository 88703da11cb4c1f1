// orbgpu-slam loop closing end to end on a short orbgpu-synth `loop` sequence (two laps of an
// ellipse, 15 s each): early in the second lap the run closes a loop at a true revisit, lowering the ATE against the same run
// with --no-loop-closing; --sequential stays byte-identical run to run and across backends.
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "slam_cli_support.hpp"

namespace {

namespace fs = std::filesystem;
using orbgpu::test::ate_rmse;
using orbgpu::test::CommandResult;
using orbgpu::test::file_lines;
using orbgpu::test::file_text;
using orbgpu::test::run_command;

// 16 s of the 30 s sequence: the second lap starts at 15 s, and the loop closes soon after.
constexpr int kFrames = 320;

class SlamLoopCli : public ::testing::Test {
 protected:
  static fs::path root_;
  static fs::path sequence_;

  static void SetUpTestSuite() {
    root_ = fs::temp_directory_path() / ("orbgpu_slam_loop_cli_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_);
    sequence_ = root_ / "seq";
    const CommandResult r = run_command(std::string(ORBGPU_SYNTH_EXE) + " --out '" + sequence_.string() +
                                            "' --duration 30 --seed 3 --preset loop --threads 2 --quiet",
                                        root_ / "synth.log");
    ASSERT_EQ(r.status, 0) << r.output;
  }
  static void TearDownTestSuite() {
    std::error_code ignored;
    fs::remove_all(root_, ignored);
  }

  static CommandResult slam(const std::string& name, const std::string& flags) {
    return run_command(std::string(ORBGPU_SLAM_EXE) + " '" + sequence_.string() + "' --out '" + (root_ / name).string() +
                           "' --quiet --mode stereo --sequential --max-frames " + std::to_string(kFrames) + " " + flags,
                       root_ / (name + ".log"));
  }
  // The run with loop closing, made once for both tests.
  static const CommandResult& with_loop_closing() {
    static const CommandResult r = slam("lc", "--gt");
    return r;
  }
  static nlohmann::json stats(const std::string& name) { return nlohmann::json::parse(file_text(root_ / name / "stats.json")); }
  // The first and last timestamp of each run of revisiting frames (revisits.csv).
  static std::vector<std::pair<std::int64_t, std::int64_t>> revisits() {
    std::vector<std::pair<std::int64_t, std::int64_t>> out;
    for (const std::string& line : file_lines(sequence_ / "mav0" / "revisits.csv")) {
      if (line[0] == '#') continue;
      std::istringstream in(line);
      std::int64_t first = 0, last = 0;
      char comma = 0;
      in >> first >> comma >> last;
      out.emplace_back(first, last);
    }
    return out;
  }
};

fs::path SlamLoopCli::root_;
fs::path SlamLoopCli::sequence_;

TEST_F(SlamLoopCli, ClosesTheLoopAtATrueRevisitAndLowersTheAte) {
  const CommandResult& with = with_loop_closing();
  ASSERT_EQ(with.status, 0) << with.output;
  const CommandResult without = slam("nolc", "--gt --no-loop-closing");
  ASSERT_EQ(without.status, 0) << without.output;

  const nlohmann::json s = stats("lc");
  EXPECT_TRUE(s["summary"]["loop_closing"].get<bool>());
  const int accepted = s["summary"]["loops_accepted"].get<int>();
  EXPECT_GE(accepted, 1) << s["loops"].dump();
  EXPECT_GE(s["summary"]["loops_detected"].get<int>(), accepted);
  EXPECT_GE(s["summary"]["loop_candidates"].get<int>(), s["summary"]["loops_detected"].get<int>());
  EXPECT_NE(with.output.find(std::to_string(accepted) + " loop(s) accepted"), std::string::npos) << with.output;
  const auto runs = revisits();
  ASSERT_FALSE(runs.empty());
  int listed = 0;
  for (const auto& loop : s["loops"]) {
    if (!loop["accepted"].get<bool>()) continue;
    ++listed;
    EXPECT_GE(loop["inliers"].get<int>(), 40);
    EXPECT_GE(loop["confirmations"].get<int>(), 1) << "confirmed in a covisible keyframe";
    EXPECT_LT(loop["loop_keyframe"].get<int>(), loop["keyframe"].get<int>());
    // Precision: the frame that closed it revisits an earlier place.
    const std::int64_t t = s["frames"][loop["frame"].get<std::size_t>()]["timestamp"].get<std::int64_t>();
    bool revisiting = false;
    for (const auto& [first, last] : runs) revisiting = revisiting || (t >= first && t <= last);
    EXPECT_TRUE(revisiting) << "a loop closed at frame " << loop["frame"] << " which revisits nothing";
  }
  EXPECT_EQ(listed, accepted);
  // Sequential, nothing moves the map while a verification or an essential graph is solved.
  EXPECT_EQ(s["summary"]["verifications_redone"].get<int>(), 0);
  EXPECT_EQ(s["summary"]["essential_graphs_redone"].get<int>(), 0);

  const nlohmann::json n = stats("nolc");
  EXPECT_FALSE(n["summary"]["loop_closing"].get<bool>());
  EXPECT_TRUE(n["loops"].empty());
  EXPECT_NE(without.output.find("no loop closing"), std::string::npos) << without.output;

  const double ate_with = ate_rmse(sequence_, root_ / "lc" / "CameraTrajectory.txt");
  const double ate_without = ate_rmse(sequence_, root_ / "nolc" / "CameraTrajectory.txt");
  EXPECT_LT(ate_with, ate_without) << "with loop closing " << ate_with << " m, without " << ate_without << " m";
}

TEST_F(SlamLoopCli, SequentialRunsAreByteIdenticalRunToRunAndAcrossBackends) {
  ASSERT_EQ(with_loop_closing().status, 0) << with_loop_closing().output;
  ASSERT_EQ(slam("again", "").status, 0);
  ASSERT_EQ(slam("portable", "--backend portable").status, 0);
  const std::string a = file_text(root_ / "lc" / "CameraTrajectory.txt");
  ASSERT_FALSE(a.empty());
  EXPECT_EQ(a, file_text(root_ / "again" / "CameraTrajectory.txt"));
  EXPECT_EQ(a, file_text(root_ / "portable" / "CameraTrajectory.txt"));
  EXPECT_EQ(file_text(root_ / "lc" / "KeyFrameTrajectory.txt"), file_text(root_ / "portable" / "KeyFrameTrajectory.txt"));
  EXPECT_GE(stats("portable")["summary"]["loops_accepted"].get<int>(), 1);
}

}  // namespace
