// Replays every committed corpus input (tests/fuzz/corpus/<harness>/, seeds and the inputs of
// past findings) through its harness, so the normal and sanitizer suites keep them fixed.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "harnesses.hpp"
#ifdef ORBGPU_FUZZ_HAS_SLAM
#include "fuzz_support.hpp"
#include "orbgpu/slam/imu_preintegration.hpp"
#include "orbgpu/slam/keyframe.hpp"
#include "orbgpu/slam/map_file.hpp"
#endif

namespace orbgpu::fuzz {
namespace {

using Harness = int (*)(const std::uint8_t*, std::size_t);

struct Case {
  const char* name;
  Harness run;
};

std::vector<std::filesystem::path> corpus_files(const std::string& harness) {
  const std::filesystem::path dir = std::filesystem::path(ORBGPU_FUZZ_CORPUS_DIR) / harness;
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.is_regular_file()) files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::vector<std::uint8_t> read_bytes(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

class CorpusReplay : public ::testing::TestWithParam<Case> {};

TEST_P(CorpusReplay, EveryInputPasses) {
  const std::vector<std::filesystem::path> files = corpus_files(GetParam().name);
  ASSERT_FALSE(files.empty()) << "no corpus for " << GetParam().name;
  for (const auto& file : files) {
    SCOPED_TRACE(file.string());
    const std::vector<std::uint8_t> bytes = read_bytes(file);
    // A harness aborts on a finding, which fails this test with the harness's message.
    EXPECT_EQ(GetParam().run(bytes.data(), bytes.size()), 0);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Harnesses, CorpusReplay,
    ::testing::Values(Case{"pgm_reader", pgm_reader}, Case{"image_loader", image_loader},
                      Case{"euroc_csv", euroc_csv}, Case{"sensor_yaml", sensor_yaml},
                      Case{"orbslam3_settings", orbslam3_settings},
                      Case{"golden_dump", golden_dump},
                      Case{"extractor_agreement", extractor_agreement},
                      Case{"trajectory_file", trajectory_file},
                      Case{"vocabulary_file", vocabulary_file}
#ifdef ORBGPU_FUZZ_HAS_SLAM
                      ,
                      Case{"map_file", map_file}
#endif
                      ),
    [](const ::testing::TestParamInfo<Case>& info) { return std::string(info.param.name); });

#ifdef ORBGPU_FUZZ_HAS_SLAM
// The map_file seed (make_seeds.py writes the layout by hand) must be a map the reader accepts,
// or the fuzzer starts from refusals only; save_map writes it back to the same bytes.
TEST(MapFileSeed, LoadsAndSavesToItsOwnBytes) {
  const std::vector<std::uint8_t> seed =
      read_bytes(std::filesystem::path(ORBGPU_FUZZ_CORPUS_DIR) / "map_file" / "seed_file");
  ASSERT_GT(seed.size(), 1u);
  ASSERT_EQ(seed[0], 0) << "the whole-file mode";
  const std::string file_bytes(seed.begin() + 1, seed.end());
  const std::filesystem::path file = ScratchDir::write("seed.map", file_bytes);
  slam::FrameContext c;
  c.camera = slam::StereoCamera{458.0, 458.0, 367.0, 248.0, 458.0 * 0.11, 752, 480};
  c.scales = ScaleTables::compute(ExtractorConfig{});
  const auto ctx = std::make_shared<const slam::FrameContext>(c);
  slam::Map map;
  const slam::MapFileSummary s = slam::load_map(file, ctx, map);
  EXPECT_EQ(s.keyframes, 2u);
  EXPECT_EQ(s.points, 4u);
  // Saved again: the same file as this build's version (the seed is a version-2 file).
  const std::filesystem::path again = ScratchDir::write("seed-again.map", "");
  slam::save_map(map, c, again);
  std::vector<std::uint8_t> saved = read_bytes(again);
  ASSERT_EQ(saved.size() + 1, seed.size());
  EXPECT_EQ(seed[1 + 8], 2);
  EXPECT_EQ(saved[8], slam::kMapFormatVersion);
  saved[8] = 2;
  EXPECT_TRUE(std::equal(saved.begin(), saved.end(), seed.begin() + 1, seed.end()));

  // The version-2 stereo-inertial seed: the inertial state, no IMU chain.
  const std::vector<std::uint8_t> v2 =
      read_bytes(std::filesystem::path(ORBGPU_FUZZ_CORPUS_DIR) / "map_file" / "seed_file_inertial_v2");
  ASSERT_GT(v2.size(), 1u);
  slam::Map v2_map;
  const slam::MapFileSummary s2 =
      slam::load_map(ScratchDir::write("seed-v2.map", std::string(v2.begin() + 1, v2.end())), ctx, v2_map);
  ASSERT_TRUE(s2.inertial.has_value());
  EXPECT_EQ(s2.inertial->refinements, 1);
  for (const slam::KeyFrame* kf : v2_map.keyframes()) EXPECT_EQ(kf->previous, nullptr);

  // The version-3 seed with the IMU chain (one step from keyframe 0 to 1) loads and saves to its
  // own bytes; the inertial payload seed is its payload (the harness adds the header, 5 sections).
  const std::vector<std::uint8_t> v3 =
      read_bytes(std::filesystem::path(ORBGPU_FUZZ_CORPUS_DIR) / "map_file" / "seed_file_inertial_v3");
  ASSERT_GT(v3.size(), 33u);
  slam::Map v3_map;
  const slam::MapFileSummary s3 =
      slam::load_map(ScratchDir::write("seed-v3.map", std::string(v3.begin() + 1, v3.end())), ctx, v3_map);
  ASSERT_TRUE(s3.inertial.has_value());
  const slam::KeyFrame* second = *v3_map.keyframes().rbegin();
  ASSERT_NE(second->previous, nullptr);
  EXPECT_EQ(second->previous->id, 0u);
  ASSERT_NE(second->imu_from_previous, nullptr);
  EXPECT_EQ(second->imu_from_previous->steps().size(), 1u);
  slam::save_map(v3_map, c, again, s3.inertial);
  const std::vector<std::uint8_t> with_chain = read_bytes(again);
  EXPECT_TRUE(std::equal(with_chain.begin(), with_chain.end(), v3.begin() + 1, v3.end()));
  const std::vector<std::uint8_t> inertial =
      read_bytes(std::filesystem::path(ORBGPU_FUZZ_CORPUS_DIR) / "map_file" / "seed_payload_inertial");
  ASSERT_GT(inertial.size(), 1u);
  ASSERT_EQ(inertial[0], 2) << "the mode with the inertial sections";
  EXPECT_TRUE(std::equal(inertial.begin() + 1, inertial.end(), v3.begin() + 1 + 32, v3.end()));
}
#endif

}  // namespace
}  // namespace orbgpu::fuzz
