// orbgpu-slam --place-recognition cnn --vpr-model FILE: bad options and model files are usage
// errors before anything runs; a run describes its keyframes, reports the retriever in
// stats.json and stays byte-identical run to run with --sequential.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "orbgpu/vpr/network.hpp"
#include "slam_cli_support.hpp"
#include "tiny_vpr_model.hpp"

namespace {

namespace fs = std::filesystem;
using orbgpu::test::CommandResult;
using orbgpu::test::file_text;
using orbgpu::test::run_command;

class SlamCnnCli : public ::testing::Test {
 protected:
  static fs::path root_;
  static fs::path sequence_;
  static fs::path model_;

  static void SetUpTestSuite() {
    root_ = fs::temp_directory_path() / ("orbgpu_slam_cnn_cli_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_);
    sequence_ = root_ / "seq";
    model_ = root_ / "tiny.orbnet";
    orbgpu::slam::testing::write_tiny_vpr_model(model_);
    const CommandResult r = run_command(std::string(ORBGPU_SYNTH_EXE) + " --out '" + sequence_.string() +
                                            "' --duration 4 --seed 5 --preset handheld --threads 2 --quiet",
                                        root_ / "synth.log");
    ASSERT_EQ(r.status, 0) << r.output;
  }
  static void TearDownTestSuite() {
    std::error_code ignored;
    fs::remove_all(root_, ignored);
  }

  static CommandResult slam(const std::string& name, const std::string& flags) {
    return run_command(std::string(ORBGPU_SLAM_EXE) + " '" + sequence_.string() + "' --out '" + (root_ / name).string() +
                           "' --quiet --mode stereo --sequential " + flags,
                       root_ / (name + ".log"));
  }
  // A usage error (exit 2) whose message contains `expected`, with nothing written.
  static void expect_usage_error(const std::string& name, const std::string& flags, const std::string& expected) {
    const CommandResult r = slam(name, flags);
    EXPECT_EQ(r.status, 2) << flags << ": " << r.output;
    EXPECT_NE(r.output.find(expected), std::string::npos) << flags << ": " << r.output;
    EXPECT_FALSE(fs::exists(root_ / name)) << flags << ": the run started";
  }
  static nlohmann::json stats(const std::string& name) { return nlohmann::json::parse(file_text(root_ / name / "stats.json")); }
};

fs::path SlamCnnCli::root_;
fs::path SlamCnnCli::sequence_;
fs::path SlamCnnCli::model_;

TEST_F(SlamCnnCli, BadOptionsAndModelFilesAreUsageErrorsBeforeAnythingRuns) {
  expect_usage_error("no_model", "--place-recognition cnn", "--vpr-model");
  expect_usage_error("model_without_cnn", "--vpr-model '" + model_.string() + "'", "--place-recognition cnn");
  expect_usage_error("unknown_method", "--place-recognition netvlad", "--place-recognition");
  expect_usage_error("without_loop_closing", "--place-recognition cnn --no-loop-closing --vpr-model '" + model_.string() + "'",
                     "--no-loop-closing");
  expect_usage_error("delta_without_cnn", "--vpr-exclude-recent 5", "--vpr-exclude-recent");
  const fs::path missing = root_ / "missing.orbnet";
  expect_usage_error("missing", "--place-recognition cnn --vpr-model '" + missing.string() + "'", missing.string());

  const std::string bytes = file_text(model_);
  const fs::path truncated = root_ / "truncated.orbnet";
  std::ofstream(truncated, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  expect_usage_error("truncated", "--place-recognition cnn --vpr-model '" + truncated.string() + "'", truncated.string());
  const fs::path foreign = root_ / "foreign.orbnet";
  std::ofstream(foreign, std::ios::binary) << "not a model file at all, just some text of reasonable length\n";
  expect_usage_error("foreign", "--place-recognition cnn --vpr-model '" + foreign.string() + "'", foreign.string());

  // A valid model whose input is a 16-channel tensor, not an image.
  orbgpu::vpr::Network tensor_input;
  tensor_input.name = "not_an_image";
  tensor_input.input = {16, 8, 8};
  orbgpu::vpr::Layer pool;
  pool.op = orbgpu::vpr::LayerOp::GlobalAveragePool;
  pool.inputs = {0};
  tensor_input.layers.push_back(pool);
  const fs::path not_image = root_ / "not_image.orbnet";
  orbgpu::vpr::save_network(tensor_input, not_image);
  expect_usage_error("not_image", "--place-recognition cnn --vpr-model '" + not_image.string() + "'", "is not an image");
}

TEST_F(SlamCnnCli, DescribesEveryKeyframeReportsTheRetrieverAndIsByteIdenticalRunToRun) {
  const std::string flags = "--place-recognition cnn --vpr-model '" + model_.string() + "'";
  const CommandResult a = slam("cnn", flags);
  ASSERT_EQ(a.status, 0) << a.output;
  ASSERT_EQ(slam("cnn_again", flags).status, 0);
  const CommandResult bow = slam("bow", "");
  ASSERT_EQ(bow.status, 0) << bow.output;
  EXPECT_NE(a.output.find("CNN place recognition (tiny_contrast (cpu))"), std::string::npos) << a.output;

  const std::string trajectory = file_text(root_ / "cnn" / "CameraTrajectory.txt");
  ASSERT_FALSE(trajectory.empty());
  EXPECT_EQ(trajectory, file_text(root_ / "cnn_again" / "CameraTrajectory.txt"));
  EXPECT_EQ(file_text(root_ / "cnn" / "KeyFrameTrajectory.txt"), file_text(root_ / "cnn_again" / "KeyFrameTrajectory.txt"));

  const nlohmann::json s = stats("cnn");
  const nlohmann::json& p = s["place_recognition"];
  EXPECT_EQ(p["method"], "cnn");
  EXPECT_EQ(p["model"], "tiny_contrast (cpu)");
  EXPECT_EQ(p["dimension"].get<int>(), 12 * 18);
  EXPECT_EQ(p["exclude_recent"].get<int>(), 20);
  EXPECT_EQ(p["top_k"].get<int>(), 5);
  const int described = p["keyframes_described"].get<int>();
  EXPECT_GE(described, 3);
  EXPECT_EQ(static_cast<int>(p["queries"].size()), described);
  EXPECT_GT(p["descriptor_ms_per_keyframe"].get<double>(), 0.0);
  EXPECT_EQ(p["loops_accepted"].get<int>(), s["summary"]["loops_accepted"].get<int>());
  EXPECT_LE(p["candidates"].get<int>(), p["survivors"].get<int>());
  // The queries of the run again: the same thresholds and survivors (timings aside).
  const nlohmann::json again_stats = stats("cnn_again");
  const nlohmann::json& again = again_stats["place_recognition"]["queries"];
  ASSERT_EQ(again.size(), p["queries"].size());
  for (std::size_t i = 0; i < again.size(); ++i) {
    EXPECT_EQ(again[i]["keyframe"], p["queries"][i]["keyframe"]);
    EXPECT_EQ(again[i]["threshold"], p["queries"][i]["threshold"]);
    EXPECT_EQ(again[i]["survivors"], p["queries"][i]["survivors"]);
  }
  const nlohmann::json b = stats("bow");
  EXPECT_EQ(b["place_recognition"]["method"], "bow");
  EXPECT_FALSE(b["place_recognition"].contains("queries"));
}

}  // namespace
