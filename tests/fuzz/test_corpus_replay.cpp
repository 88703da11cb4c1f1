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
  const std::filesystem::path again = ScratchDir::write("seed-again.map", "");
  slam::save_map(map, c, again);
  const std::vector<std::uint8_t> saved = read_bytes(again);
  EXPECT_TRUE(std::equal(saved.begin(), saved.end(), seed.begin() + 1, seed.end()));

  // The inertial payload seed under the header the harness gives it (4 sections): saved with its
  // state, it is that seed's payload again.
  const std::vector<std::uint8_t> inertial =
      read_bytes(std::filesystem::path(ORBGPU_FUZZ_CORPUS_DIR) / "map_file" / "seed_payload_inertial");
  ASSERT_GT(inertial.size(), 1u);
  ASSERT_EQ(inertial[0], 2) << "the mode with the inertial section";
  slam::save_map(map, c, again, slam::InertialMapState{true, 1, 1250000000, {{0.001, -0.002, 0.003}, {-0.04, 0.05, 0.06}}});
  const std::vector<std::uint8_t> with_state = read_bytes(again);
  ASSERT_GT(with_state.size(), 32u);
  EXPECT_EQ(with_state[12], 4) << "four sections";
  EXPECT_TRUE(std::equal(with_state.begin() + 32, with_state.end(), inertial.begin() + 1, inertial.end()));
  slam::Map again_map;
  const slam::MapFileSummary t = slam::load_map(again, ctx, again_map);
  ASSERT_TRUE(t.inertial.has_value());
  EXPECT_EQ(t.inertial->refinements, 1);
}
#endif

}  // namespace
}  // namespace orbgpu::fuzz
