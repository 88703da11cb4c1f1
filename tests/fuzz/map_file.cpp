// Fuzzes the map-file reader of orbgpu_slam (load_map, docs/slam.md "Map reuse"). The first byte
// picks the mode: 0, the rest is a whole file; 1 and 2, the rest is a payload to which the harness
// adds a valid header (magic, this build's version, 3 or 5 sections (with the inertial state and
// the IMU chain), length and checksum), so that the sections' decoding and the cross-checks are
// reached. Every input loads or throws MapFileError.
// A map that loads has the announced size, its links agree both ways, and it saves to a file
// that loads and saves again to the same bytes.
#include <fstream>
#include <iterator>
#include <string>

#include "fuzz_support.hpp"
#include "orbgpu/slam/map_file.hpp"
#include "orbgpu/slam/map_point.hpp"

namespace orbgpu::fuzz {
namespace {

// The map file's header checksum (FNV-1a 64 over the payload's bytes), written out again here on
// purpose.
std::uint64_t checksum(const std::string& payload) {
  std::uint64_t hash = 0xcbf29ce484222325ull;
  for (const char c : payload) hash = (hash ^ static_cast<unsigned char>(c)) * 0x100000001b3ull;
  return hash;
}

void put_u32(std::string& out, std::uint32_t v) {
  for (int b = 0; b < 4; ++b) out += static_cast<char>((v >> (8 * b)) & 0xff);
}
void put_u64(std::string& out, std::uint64_t v) {
  for (int b = 0; b < 8; ++b) out += static_cast<char>((v >> (8 * b)) & 0xff);
}

std::string sealed(const std::string& payload, std::uint32_t sections) {
  std::string file = "ORBGPUMP";
  put_u32(file, slam::kMapFormatVersion);
  put_u32(file, sections);
  put_u64(file, payload.size());
  put_u64(file, checksum(payload));
  return file + payload;
}

// The rig of the seeds (tests/fuzz/make_seeds.py writes the same numbers).
std::shared_ptr<const slam::FrameContext> context() {
  static const std::shared_ptr<const slam::FrameContext> ctx = [] {
    slam::FrameContext c;
    c.camera = slam::StereoCamera{458.0, 458.0, 367.0, 248.0, 458.0 * 0.11, 752, 480};
    c.scales = ScaleTables::compute(ExtractorConfig{});
    c.th_depth = 35 * c.camera.baseline();
    return std::make_shared<const slam::FrameContext>(c);
  }();
  return ctx;
}

std::string read(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void check_map(const slam::Map& map, const slam::MapFileSummary& summary) {
  check(summary.keyframes == map.keyframe_count() && summary.keyframes > 0, "the summary's keyframe count is wrong");
  check(summary.points == map.point_count(), "the summary's point count is wrong");
  for (const slam::KeyFrame* kf : map.keyframes())
    for (std::size_t i = 0; i < kf->points.size(); ++i)
      if (const slam::MapPoint* p = kf->points[i]) check(p->index_in(kf) == static_cast<int>(i), "a one-way link");
  for (const slam::MapPoint* p : map.points()) {
    check(p->reference != nullptr, "a point without a reference keyframe");
    for (const auto& [kf, index] : p->observations())
      check(index >= 0 && index < kf->size() && kf->points[static_cast<std::size_t>(index)] == p,
            "an observation of a keypoint that refers to another point");
  }
}

}  // namespace

int map_file(const std::uint8_t* data, std::size_t size) {
  ByteReader in(data, size);
  const int mode = in.byte() % 3;
  const std::string rest(in.rest());
  // Modes 1 and 2: camera, keyframes and map points, and the inertial sections in mode 2.
  const std::filesystem::path file = ScratchDir::write("map", mode == 0 ? rest : sealed(rest, mode == 1 ? 3 : 5));
  slam::Map map;
  slam::MapFileSummary summary;
  try {
    summary = slam::load_map(file, context(), map);
  } catch (const slam::MapFileError&) {
    check(map.all_keyframes().empty() && map.point_count() == 0, "a refused file left keyframes or points behind");
    return 0;
  }
  check_map(map, summary);
  const std::filesystem::path again = ScratchDir::write("again.map", ""), third = ScratchDir::write("third.map", "");
  slam::save_map(map, *context(), again, summary.inertial);
  slam::Map reloaded;
  const slam::MapFileSummary second = slam::load_map(again, context(), reloaded);
  check_map(reloaded, second);
  check(second.inertial.has_value() == summary.inertial.has_value(), "the inertial state was lost or made up");
  slam::save_map(reloaded, *context(), third, second.inertial);
  check(read(again) == read(third), "a loaded map does not save to the same bytes twice");
  return 0;
}

}  // namespace orbgpu::fuzz

ORBGPU_FUZZ_ENTRY(map_file)
