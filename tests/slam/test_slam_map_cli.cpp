// orbgpu-slam map reuse end to end: a map saved after one orbgpu-synth sequence is loaded for a
// second sequence of the same scene (another trajectory seed), which relocalizes in it and
// tracks; --localize adds nothing; --sequential runs with a loaded map are byte-identical; bad
// map files and another calibration exit with status 2; a failed save keeps the old file.
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "orbgpu/io/stereo_sequence.hpp"
#include "orbgpu/slam/keyframe.hpp"
#include "orbgpu/slam/frame_context.hpp"
#include "orbgpu/slam/map.hpp"
#include "orbgpu/slam/map_file.hpp"
#include "slam_cli_support.hpp"

namespace {

namespace fs = std::filesystem;
using orbgpu::test::ate_rmse;
using orbgpu::test::CommandResult;
using orbgpu::test::file_lines;
using orbgpu::test::file_text;
using orbgpu::test::run_command;

constexpr int kMapFrames = 80;    // sequence A: 4 s at 20 Hz, mapped and saved
constexpr int kReuseFrames = 60;  // sequence B: 3 s, same scene, another trajectory

class SlamMapCli : public ::testing::Test {
 protected:
  static fs::path root_, seq_a_, seq_b_, map_;
  static nlohmann::json mapping_;

  static void SetUpTestSuite() {
    root_ = fs::temp_directory_path() / ("orbgpu_slam_map_cli_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_);
    seq_a_ = root_ / "a";
    seq_b_ = root_ / "b";
    map_ = root_ / "a.map";
    const std::string synth = std::string(ORBGPU_SYNTH_EXE) + " --preset handheld --seed 3 --threads 2 --out '";
    CommandResult r = run_command(synth + seq_a_.string() + "' --duration 4", root_ / "synth_a.log");
    ASSERT_EQ(r.status, 0) << r.output;
    r = run_command(synth + seq_b_.string() + "' --duration 3 --trajectory-seed 4", root_ / "synth_b.log");
    ASSERT_EQ(r.status, 0) << r.output;
    r = slam(seq_a_, "map", "--sequential --save-map '" + map_.string() + "'");
    ASSERT_EQ(r.status, 0) << r.output;
    mapping_ = stats("map");
  }
  static void TearDownTestSuite() {
    std::error_code ignored;
    fs::remove_all(root_, ignored);
  }

  static CommandResult slam(const fs::path& sequence, const std::string& name, const std::string& flags) {
    return run_command(std::string(ORBGPU_SLAM_EXE) + " '" + sequence.string() + "' --out '" + (root_ / name).string() +
                           "' --quiet --mode stereo " + flags,
                       root_ / (name + ".log"));
  }
  static CommandResult reuse(const std::string& name, const fs::path& map, const std::string& flags) {
    return slam(seq_b_, name, "--load-map '" + map.string() + "' " + flags);
  }
  static CommandResult inertial(const fs::path& sequence, const std::string& name, const std::string& flags) {
    return run_command(std::string(ORBGPU_SLAM_EXE) + " '" + sequence.string() + "' --out '" + (root_ / name).string() +
                           "' --quiet --sequential --mode stereo-inertial " + flags,
                       root_ / (name + ".log"));
  }
  // Sequence A mapped stereo-inertially and saved (made by the first test that needs it).
  static fs::path si_map() {
    const fs::path file = root_ / "si.map";
    if (!fs::exists(file)) {
      const CommandResult r = inertial(seq_a_, "si_map", "--save-map '" + file.string() + "'");
      EXPECT_EQ(r.status, 0) << r.output;
    }
    return file;
  }
  static nlohmann::json stats(const std::string& name) { return nlohmann::json::parse(file_text(root_ / name / "stats.json")); }
  static std::size_t saved_keyframes() { return mapping_["map"]["saved_to"]["keyframes"].get<std::size_t>(); }
  static std::string bytes(const fs::path& p) { return file_text(p); }
  static void write(const fs::path& p, const std::string& bytes) {
    std::ofstream out(p, std::ios::binary | std::ios::trunc);
    out << bytes;
  }
};

fs::path SlamMapCli::root_;
fs::path SlamMapCli::seq_a_;
fs::path SlamMapCli::seq_b_;
fs::path SlamMapCli::map_;
nlohmann::json SlamMapCli::mapping_;

TEST_F(SlamMapCli, MappingRunReportsTheSavedMap) {
  const auto& m = mapping_["map"];
  EXPECT_TRUE(m["loaded_from"].is_null());
  EXPECT_EQ(m["saved_to"]["file"], map_.string());
  EXPECT_EQ(m["saved_to"]["bytes"].get<std::uintmax_t>(), fs::file_size(map_));
  EXPECT_EQ(m["saved_to"]["keyframes"], m["keyframes"]);
  EXPECT_EQ(m["saved_to"]["points"], m["points"]);
  EXPECT_GT(saved_keyframes(), 3u);
  EXPECT_EQ(mapping_["summary"]["tracked"], kMapFrames);
  // A stereo run writes this build's version with the three stereo sections (no IMU).
  const std::string file = bytes(map_);
  ASSERT_GT(file.size(), 32u);
  EXPECT_EQ(static_cast<unsigned char>(file[8]), orbgpu::slam::kMapFormatVersion);
  EXPECT_EQ(file[12], 3);
}

TEST_F(SlamMapCli, LocalizeRelocalizesThenTracksWithoutAddingKeyframes) {
  const CommandResult r = reuse("localize", map_, "--localize --sequential --gt");
  ASSERT_EQ(r.status, 0) << r.output;
  const nlohmann::json s = stats("localize");
  EXPECT_EQ(s["map"]["loaded_from"]["keyframes"].get<std::size_t>(), saved_keyframes());
  EXPECT_EQ(s["map"]["keyframes"].get<std::size_t>(), saved_keyframes());
  EXPECT_EQ(s["map"]["points"], mapping_["map"]["points"]);
  EXPECT_TRUE(s["map"]["localize"].get<bool>());
  EXPECT_EQ(s["summary"]["keyframes"], 0);
  EXPECT_EQ(s["summary"]["maps"], 1);
  EXPECT_TRUE(file_lines(root_ / "localize" / "KeyFrameTrajectory.txt").empty());
  const auto& frames = s["frames"];
  ASSERT_EQ(frames.size(), static_cast<std::size_t>(kReuseFrames));
  int relocalized_at = -1;
  for (int i = 0; i < kReuseFrames && relocalized_at < 0; ++i)
    if (frames[static_cast<std::size_t>(i)]["relocalized"].get<bool>()) relocalized_at = i;
  ASSERT_GE(relocalized_at, 0) << r.output;
  EXPECT_LT(relocalized_at, 5);
  for (int i = 0; i < relocalized_at; ++i) EXPECT_EQ(frames[static_cast<std::size_t>(i)]["state"], "relocalizing") << i;
  for (int i = relocalized_at; i < kReuseFrames; ++i) {
    const auto& f = frames[static_cast<std::size_t>(i)];
    EXPECT_EQ(f["state"], "ok") << i;
    EXPECT_FALSE(f["keyframe"].get<bool>()) << i;
    EXPECT_FALSE(f["new_map"].get<bool>()) << i;
    EXPECT_EQ(f["map_keyframes"].get<std::size_t>(), saved_keyframes()) << i;
  }
  EXPECT_LT(ate_rmse(seq_b_, root_ / "localize" / "CameraTrajectory.txt"), 0.05);
}

// Stereo-inertial map reuse: a map saved after the IMU initialization is loaded by a
// stereo-inertial run, which goes on inertially after relocalizing (the initialization restored,
// not repeated); the stereo map (no inertial state) loads too and leaves the initialization to
// be done anew, which localization alone (no keyframes) never does.
TEST_F(SlamMapCli, StereoInertialMapReuseGoesOnInertially) {
  const auto kinds = [](const nlohmann::json& stats) {
    std::vector<std::string> out;
    for (const auto& e : stats["inertial_events"]) out.push_back(e["kind"].get<std::string>());
    return out;
  };
  const auto has = [](const std::vector<std::string>& v, const std::string& kind) {
    return std::find(v.begin(), v.end(), kind) != v.end();
  };
  ASSERT_FALSE(si_map().empty());
  ASSERT_TRUE(has(kinds(stats("si_map")), "initialized")) << "the mapping run must initialize the IMU to test its reuse";

  CommandResult r = inertial(seq_b_, "si_localize", "--load-map '" + si_map().string() + "' --localize");
  ASSERT_EQ(r.status, 0) << r.output;
  const nlohmann::json s = stats("si_localize");
  EXPECT_EQ(s["summary"]["mode"], "stereo-inertial");
  EXPECT_TRUE(has(kinds(s), "restored"));
  EXPECT_FALSE(has(kinds(s), "initialized"));
  EXPECT_EQ(s["summary"]["keyframes"], 0);
  const auto& frames = s["frames"];
  ASSERT_EQ(frames.size(), static_cast<std::size_t>(kReuseFrames));
  int relocalized_at = -1;
  for (int i = 0; i < kReuseFrames && relocalized_at < 0; ++i)
    if (frames[static_cast<std::size_t>(i)]["relocalized"].get<bool>()) relocalized_at = i;
  ASSERT_GE(relocalized_at, 0) << r.output;
  EXPECT_LT(relocalized_at, 5);
  for (int i = relocalized_at; i < kReuseFrames; ++i) {
    const auto& f = frames[static_cast<std::size_t>(i)];
    EXPECT_EQ(f["state"], "ok") << i;
    EXPECT_TRUE(f["imu_initialized"].get<bool>()) << i;
    EXPECT_EQ(f["map_keyframes"], s["map"]["loaded_from"]["keyframes"]) << i;
  }

  r = inertial(seq_b_, "si_stereo_map", "--load-map '" + map_.string() + "' --localize");
  ASSERT_EQ(r.status, 0) << r.output;
  const nlohmann::json t = stats("si_stereo_map");
  EXPECT_FALSE(has(kinds(t), "restored"));
  int tracked = 0;
  for (const auto& f : t["frames"]) {
    tracked += f["state"] == "ok" ? 1 : 0;
    EXPECT_FALSE(f["imu_initialized"].get<bool>());
  }
  EXPECT_GT(tracked, kReuseFrames - 5);
}

// Extending a stereo-inertial map (version 3, with the IMU chain): the run goes on inertially
// from the restored initialization, its first keyframe follows the newest loaded one in the
// inertial chain (without IMU between them: another sequence), so the saved map is one chain;
// --sequential runs are byte-identical.
TEST_F(SlamMapCli, StereoInertialExtendContinuesTheChainAndIsByteIdentical) {
  const fs::path source = si_map();
  for (const char* name : {"si_extend_a", "si_extend_b"}) {
    const CommandResult r =
        inertial(seq_b_, name, "--load-map '" + source.string() + "' --save-map '" + (root_ / name).string() + ".map'");
    ASSERT_EQ(r.status, 0) << r.output;
  }
  const nlohmann::json s = stats("si_extend_a");
  bool restored = false;
  for (const auto& e : s["inertial_events"]) {
    restored = restored || e["kind"] == "restored";
    EXPECT_NE(e["kind"], "initialized") << "the initialization is restored, not repeated";
  }
  EXPECT_TRUE(restored);
  EXPECT_GT(s["summary"]["keyframes"].get<std::size_t>(), 0u);
  EXPECT_EQ(s["summary"]["maps"], 1);
  int inertial_frames = 0;
  for (const auto& f : s["frames"]) inertial_frames += f["state"] == "ok" && f["imu_initialized"].get<bool>() ? 1 : 0;
  EXPECT_GT(inertial_frames, kReuseFrames - 5);
  for (const char* file : {"CameraTrajectory.txt", "KeyFrameTrajectory.txt", "stats.json"}) {
    const std::string a = bytes(root_ / "si_extend_a" / file);
    ASSERT_FALSE(a.empty()) << file;
    if (std::string(file) != "stats.json") EXPECT_EQ(a, bytes(root_ / "si_extend_b" / file)) << file;
  }
  EXPECT_EQ(bytes(root_ / "si_extend_a.map"), bytes(root_ / "si_extend_b.map"));

  using namespace orbgpu;
  slam::FrameContext ctx;
  ctx.camera = slam::camera_of(io::StereoSequence::open(seq_a_)->rig());
  ctx.scales = ScaleTables::compute(ExtractorConfig{});
  const auto context = std::make_shared<const slam::FrameContext>(ctx);
  const auto chain_ends = [&context](const fs::path& file, int& unmeasured) {
    slam::Map map;
    const slam::MapFileSummary m = slam::load_map(file, context, map);
    EXPECT_TRUE(m.inertial.has_value() && m.inertial->imu_initialized) << file;
    int starts = 0;
    unmeasured = 0;
    for (const slam::KeyFrame* kf : map.keyframes()) {
      starts += kf->previous ? 0 : 1;
      unmeasured += kf->previous && !kf->imu_from_previous ? 1 : 0;
    }
    return starts;
  };
  int unmeasured_source = 0, unmeasured_extended = 0;
  EXPECT_EQ(chain_ends(source, unmeasured_source), 1) << "one chain from the root";
  EXPECT_EQ(chain_ends(root_ / "si_extend_a.map", unmeasured_extended), 1) << "the new keyframes continue the loaded chain";
  EXPECT_GT(unmeasured_extended, unmeasured_source) << "the link across the load has no IMU";
}

TEST_F(SlamMapCli, ExtendAddsKeyframesAndSequentialRunsAreByteIdentical) {
  for (const char* name : {"extend_a", "extend_b"}) {
    const CommandResult r = reuse(name, map_, "--sequential --save-map '" + (root_ / name).string() + ".map'");
    ASSERT_EQ(r.status, 0) << r.output;
  }
  const nlohmann::json s = stats("extend_a");
  EXPECT_FALSE(s["map"]["localize"].get<bool>());
  EXPECT_GT(s["map"]["keyframes"].get<std::size_t>(), saved_keyframes());
  EXPECT_GT(s["summary"]["keyframes"].get<std::size_t>(), 0u);
  EXPECT_EQ(s["summary"]["maps"], 1);
  for (const char* file : {"CameraTrajectory.txt", "KeyFrameTrajectory.txt"}) {
    const std::string a = bytes(root_ / "extend_a" / file);
    ASSERT_FALSE(a.empty()) << file;
    EXPECT_EQ(a, bytes(root_ / "extend_b" / file)) << file;
  }
  EXPECT_EQ(bytes(root_ / "extend_a.map"), bytes(root_ / "extend_b.map"));
}

// The CLI's map file, loaded with the run's camera and pyramid and saved again, is the same file.
TEST_F(SlamMapCli, SavedMapRoundTripsByteForByte) {
  using namespace orbgpu;
  slam::FrameContext ctx;
  ctx.camera = slam::camera_of(io::StereoSequence::open(seq_a_)->rig());
  ctx.scales = ScaleTables::compute(ExtractorConfig{});
  slam::Map map;
  slam::load_map(map_, std::make_shared<const slam::FrameContext>(ctx), map);
  const fs::path again = root_ / "again.map";
  slam::save_map(map, ctx, again);
  EXPECT_EQ(bytes(again), bytes(map_));
}

TEST_F(SlamMapCli, BadMapFilesExitWithStatus2) {
  const std::string good = bytes(map_);
  ASSERT_GT(good.size(), 100u);
  std::string flipped = good, newer = good;
  flipped[good.size() / 3] = static_cast<char>(flipped[good.size() / 3] ^ 0x40);
  newer[8] = static_cast<char>(orbgpu::slam::kMapFormatVersion + 1);
  std::vector<unsigned char> png;
  ASSERT_TRUE(cv::imencode(".png", cv::Mat(16, 16, CV_8U, cv::Scalar(9)), png));
  const struct {
    const char* name;
    std::string contents;
    const char* message;
  } cases[] = {{"empty", "", "is empty"},
               {"truncated", good.substr(0, good.size() / 2), "is truncated"},
               {"header_only", good.substr(0, 20), "is truncated"},
               {"flipped", flipped, "checksum"},
               {"png", std::string(png.begin(), png.end()), "not an orbgpu map file"},
               {"newer", newer, "newer"}};
  for (const auto& c : cases) {
    const fs::path file = root_ / (std::string(c.name) + ".map");
    write(file, c.contents);
    const CommandResult r = reuse(std::string("bad_") + c.name, file, "--localize --max-frames 3");
    EXPECT_EQ(r.status, 2) << c.name << ": " << r.output;
    EXPECT_NE(r.output.find("--load-map: map file " + file.string() + ": "), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(c.message), std::string::npos) << c.name << ": " << r.output;
  }
  const CommandResult missing = reuse("bad_missing", root_ / "none.map", "--localize --max-frames 3");
  EXPECT_EQ(missing.status, 2) << missing.output;
  EXPECT_NE(missing.output.find("does not exist"), std::string::npos) << missing.output;
}

TEST_F(SlamMapCli, AnotherCalibrationExitsWithStatus2) {
  // Sequence B's images under another focal length.
  const fs::path other = root_ / "other_calibration";
  fs::create_directories(other / "mav0");
  for (const auto& entry : fs::directory_iterator(seq_b_ / "mav0")) {
    const std::string name = entry.path().filename().string();
    if (name == "cam0" || name == "cam1") {
      fs::create_directories(other / "mav0" / name);
      fs::create_directory_symlink(entry.path() / "data", other / "mav0" / name / "data");
      fs::copy_file(entry.path() / "data.csv", other / "mav0" / name / "data.csv");
      std::string yaml = file_text(entry.path() / "sensor.yaml");
      const std::string from = "intrinsics: [458, 458,", to = "intrinsics: [470, 470,";
      const auto at = yaml.find(from);
      ASSERT_NE(at, std::string::npos) << yaml;
      yaml.replace(at, from.size(), to);
      write(other / "mav0" / name / "sensor.yaml", yaml);
    } else {
      fs::create_symlink(entry.path(), other / "mav0" / name);
    }
  }
  const CommandResult r = slam(other, "other_calibration_run", "--load-map '" + map_.string() + "' --localize --max-frames 3");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("another calibration"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("fx 458 in the map, 470 in this run"), std::string::npos) << r.output;
}

TEST_F(SlamMapCli, OptionsThatCannotWorkExitWithStatus2) {
  EXPECT_EQ(slam(seq_b_, "localize_alone", "--localize --max-frames 3").status, 2);
  const CommandResult nowhere = slam(seq_b_, "nowhere", "--max-frames 3 --save-map '" + (root_ / "no" / "such" / "x.map").string() + "'");
  EXPECT_EQ(nowhere.status, 2) << nowhere.output;
  EXPECT_NE(nowhere.output.find("does not exist"), std::string::npos) << nowhere.output;
}

TEST_F(SlamMapCli, AFailedSaveKeepsTheExistingMap) {
  const fs::path target = root_ / "kept.map";
  fs::copy_file(map_, target);
  fs::path partial = target;
  partial += ".partial";
  fs::create_directories(partial);  // the temporary file cannot be created
  const CommandResult r = slam(seq_b_, "failed_save", "--max-frames 30 --save-map '" + target.string() + "'");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("--save-map: map file " + target.string()), std::string::npos) << r.output;
  EXPECT_EQ(bytes(target), bytes(map_));
}

}  // namespace
