// Map files (map_file.hpp): a synthetic map saved, loaded and saved again byte for byte; bad
// files (missing, empty, truncated, corrupt, foreign, newer, another calibration) are clear
// errors that leave the map empty; a failed save keeps the file it would have replaced.
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "orbgpu/slam/keyframe.hpp"
#include "orbgpu/slam/map.hpp"
#include "orbgpu/slam/map_file.hpp"
#include "orbgpu/slam/map_point.hpp"
#include "slam_test_support.hpp"

namespace orbgpu::slam {
namespace {

namespace fs = std::filesystem;
using Bytes = std::vector<unsigned char>;

// Four keyframes along a line seeing one set of points, a spanning tree, stereo and mono keypoints.
struct MapScene {
  std::shared_ptr<const FrameContext> ctx = testing::make_context();
  Map map;
};

void build(MapScene& s, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> octave(0, 3);
  std::vector<testing::ObservedPoint> obs;
  for (const auto& x : testing::random_scene(300, rng, s.ctx->camera))
    obs.push_back({x, testing::random_descriptor(rng), octave(rng), 0});
  std::vector<MapPoint*> points(obs.size(), nullptr);
  std::vector<KeyFrame*> kfs;
  for (int k = 0; k < 4; ++k) {
    const Rigid3 T{so3_exp({0, 0.02 * k, 0}), {-0.2 * k, 0, 0}};
    std::vector<int> index_of;
    Frame f(static_cast<std::uint64_t>(10 * k), 1000 + k, s.ctx, testing::observe(obs, T, *s.ctx, 0.3, rng, index_of, 5.0));
    f.T_cw = T;
    KeyFrame* kf = s.map.create_keyframe(f);
    kf->is_root = k == 0;
    kf->has_nav = k == 3;
    kf->nav.v_wb = {0.1 * k, 0.2, 0.3};
    kfs.push_back(kf);
    for (std::size_t i = 0; i < obs.size(); ++i) {
      if (index_of[i] < 0) continue;
      if (!points[i]) points[i] = s.map.create_point(obs[i].position, kf, obs[i].descriptor);
      points[i]->add_observation(kf, index_of[i]);
      kf->add_point(points[i], index_of[i]);
    }
  }
  for (MapPoint* p : points)
    if (p) {
      p->update_normal_and_depth(s.ctx->scales);
      p->compute_distinctive_descriptor();
      p->visible = 7;
      p->found = 5;
      s.map.add(p);
    }
  for (KeyFrame* kf : kfs) {
    kf->update_connections();
    s.map.add(kf);
  }
  // A closed loop between the last keyframe and the first.
  kfs.back()->loop_edges.insert(kfs.front());
  kfs.front()->loop_edges.insert(kfs.back());
}

Bytes read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return Bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}
void write_bytes(const fs::path& p, const Bytes& b) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(b.data()), static_cast<std::streamsize>(b.size()));
}

// FNV-1a 64 over the payload (after the 32-byte header), written into the header's last field.
void fix_checksum(Bytes& b) {
  std::uint64_t h = 14695981039346656037ull;
  for (std::size_t i = 32; i < b.size(); ++i) {
    h ^= b[i];
    h *= 1099511628211ull;
  }
  for (int i = 0; i < 8; ++i) b[24 + static_cast<std::size_t>(i)] = static_cast<unsigned char>(h >> (8 * i));
}

// A stereo-inertial run's state, saved with the scene (the corruption tests then reach it too).
InertialMapState inertial_state() {
  InertialMapState s;
  s.imu_initialized = true;
  s.refinements = 1;
  s.initialized_at_ns = 1003;
  s.bias.gyro = {0.001, -0.002, 0.003};
  s.bias.accel = {-0.04, 0.05, 0.06};
  return s;
}

void expect_same_state(const InertialMapState& a, const InertialMapState& b) {
  EXPECT_EQ(a.imu_initialized, b.imu_initialized);
  EXPECT_EQ(a.refinements, b.refinements);
  EXPECT_EQ(a.initialized_at_ns, b.initialized_at_ns);
  EXPECT_EQ(a.bias.gyro, b.bias.gyro);
  EXPECT_EQ(a.bias.accel, b.bias.accel);
}

class MapFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("orbgpu_map_file_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    build(scene_, 7);
    file_ = dir_ / "scene.map";
    save_map(scene_.map, *scene_.ctx, file_, inertial_state());
    bytes_ = read_bytes(file_);
  }
  void TearDown() override {
    std::error_code ignored;
    fs::remove_all(dir_, ignored);
  }
  // Loads `bytes` from a file; returns the MapFileError's message ("" when it loaded).
  std::string load_error(const Bytes& bytes, std::shared_ptr<const FrameContext> ctx = nullptr) {
    const fs::path p = dir_ / "bad.map";
    write_bytes(p, bytes);
    return load_error(p, ctx ? ctx : scene_.ctx);
  }
  static std::string load_error(const fs::path& p, std::shared_ptr<const FrameContext> ctx) {
    Map map;
    try {
      load_map(p, ctx, map);
    } catch (const MapFileError& e) {
      EXPECT_EQ(map.keyframe_count(), 0u);
      EXPECT_EQ(map.point_count(), 0u);
      EXPECT_TRUE(map.all_keyframes().empty());
      EXPECT_NE(std::string(e.what()).find(p.string()), std::string::npos) << e.what();
      return e.what();
    }
    return "";
  }

  MapScene scene_;
  fs::path dir_, file_;
  Bytes bytes_;
};

TEST_F(MapFile, RoundTripIsByteIdenticalAndKeepsTheMap) {
  Map loaded;
  const MapFileSummary s = load_map(file_, scene_.ctx, loaded);
  EXPECT_EQ(s.keyframes, scene_.map.keyframe_count());
  EXPECT_EQ(s.points, scene_.map.point_count());
  EXPECT_EQ(s.bytes, bytes_.size());
  ASSERT_TRUE(s.inertial.has_value());
  expect_same_state(*s.inertial, inertial_state());
  const fs::path again = dir_ / "again.map";
  save_map(loaded, *scene_.ctx, again, s.inertial);
  EXPECT_EQ(read_bytes(again), bytes_);

  ASSERT_EQ(loaded.keyframe_count(), scene_.map.keyframe_count());
  auto a = scene_.map.keyframes().begin();
  for (const KeyFrame* b : loaded.keyframes()) {
    const KeyFrame* orig = *a++;
    EXPECT_EQ(b->id, orig->id);
    EXPECT_EQ(b->frame_id, orig->frame_id);
    EXPECT_EQ(b->timestamp_ns, orig->timestamp_ns);
    EXPECT_EQ(b->T_cw.R, orig->T_cw.R);
    EXPECT_EQ(b->T_cw.t, orig->T_cw.t);
    EXPECT_EQ(b->is_root, orig->is_root);
    EXPECT_EQ(b->parent ? b->parent->id : 99, orig->parent ? orig->parent->id : 99);
    std::vector<std::uint64_t> lb, lo;
    for (const KeyFrame* k : b->loop_edges) lb.push_back(k->id);
    for (const KeyFrame* k : orig->loop_edges) lo.push_back(k->id);
    EXPECT_EQ(lb, lo);
    EXPECT_EQ(b->loop_edges.empty(), b->id != 0 && b->id != 3);
    EXPECT_EQ(b->has_nav, orig->has_nav);
    EXPECT_EQ(b->nav.v_wb, orig->nav.v_wb);
    ASSERT_EQ(b->size(), orig->size());
    EXPECT_EQ(cv::norm(b->features->descriptors, orig->features->descriptors, cv::NORM_L1), 0.0);
    EXPECT_EQ(b->features->depth, orig->features->depth);
    EXPECT_EQ(b->features->u_right, orig->features->u_right);
    for (int i = 0; i < b->size(); ++i) {
      const auto& kb = b->features->keys[static_cast<std::size_t>(i)];
      const auto& ko = orig->features->keys[static_cast<std::size_t>(i)];
      EXPECT_EQ(kb.pt, ko.pt);
      EXPECT_EQ(kb.octave, ko.octave);
      const MapPoint* pb = b->points[static_cast<std::size_t>(i)];
      const MapPoint* po = orig->points[static_cast<std::size_t>(i)];
      ASSERT_EQ(pb == nullptr, po == nullptr) << i;
      if (pb) EXPECT_EQ(pb->id, po->id);
    }
    // Covisibility, recomputed on load, is the original's.
    std::vector<std::pair<std::uint64_t, int>> wb, wo;
    for (const auto& [kf, w] : b->connections()) wb.emplace_back(kf->id, w);
    for (const auto& [kf, w] : orig->connections()) wo.emplace_back(kf->id, w);
    EXPECT_EQ(wb, wo);
    EXPECT_FALSE(wb.empty());
  }
  ASSERT_EQ(loaded.point_count(), scene_.map.point_count());
  auto p = scene_.map.points().begin();
  for (const MapPoint* b : loaded.points()) {
    const MapPoint* orig = *p++;
    EXPECT_EQ(b->position, orig->position);
    EXPECT_EQ(b->normal, orig->normal);
    EXPECT_EQ(b->min_distance, orig->min_distance);
    EXPECT_EQ(b->max_distance, orig->max_distance);
    EXPECT_EQ(b->observation_count(), orig->observation_count());
    EXPECT_EQ(b->reference->id, orig->reference->id);
    EXPECT_EQ(b->visible, 7);
    EXPECT_EQ(b->found, 5);
    EXPECT_EQ(cv::norm(b->descriptor, orig->descriptor, cv::NORM_L1), 0.0);
  }
}

TEST_F(MapFile, BadKeyframesAndPointsAreLeftOutAndIdsRenumbered) {
  KeyFrame* culled = *std::next(scene_.map.keyframes().begin());
  culled->set_bad();
  ASSERT_TRUE(culled->bad);
  scene_.map.purge_bad();
  const fs::path p = dir_ / "culled.map";
  save_map(scene_.map, *scene_.ctx, p);
  Map loaded;
  const MapFileSummary s = load_map(p, scene_.ctx, loaded);
  EXPECT_EQ(s.keyframes, scene_.map.keyframe_count());
  std::uint64_t expected = 0;
  for (const KeyFrame* kf : loaded.keyframes()) {
    EXPECT_EQ(kf->id, expected++);
    if (!kf->is_root) {
      ASSERT_NE(kf->parent, nullptr);
      EXPECT_TRUE(kf->parent->children.count(const_cast<KeyFrame*>(kf)));
    }
  }
  for (const MapPoint* pt : loaded.points()) EXPECT_FALSE(pt->observations().empty());
}

TEST_F(MapFile, MissingAndEmptyFiles) {
  EXPECT_NE(load_error(dir_ / "nothing.map", scene_.ctx).find("does not exist"), std::string::npos);
  EXPECT_NE(load_error(Bytes{}).find("is empty"), std::string::npos);
  EXPECT_NE(load_error(dir_, scene_.ctx).find("directory"), std::string::npos);
}

TEST_F(MapFile, TruncatedAtAnyOffsetIsAnError) {
  std::vector<std::size_t> cuts;
  for (std::size_t n = 1; n < 64; ++n) cuts.push_back(n);
  for (std::size_t n = bytes_.size() - 80; n < bytes_.size(); ++n) cuts.push_back(n);  // the inertial section
  for (std::size_t n = 64; n < bytes_.size(); n += bytes_.size() / 97) cuts.push_back(n);
  cuts.push_back(bytes_.size() - 1);
  for (const std::size_t n : cuts) {
    const std::string e = load_error(Bytes(bytes_.begin(), bytes_.begin() + static_cast<std::ptrdiff_t>(n)));
    EXPECT_FALSE(e.empty()) << n;
    if (n >= 32) EXPECT_NE(e.find("truncated"), std::string::npos) << n << ": " << e;
  }
}

TEST_F(MapFile, AFlippedByteAnywhereIsAnError) {
  std::vector<std::size_t> at;
  for (std::size_t i = 0; i < bytes_.size(); i += (i < 64 ? 1 : bytes_.size() / 211)) at.push_back(i);
  for (std::size_t i = bytes_.size() - 80; i < bytes_.size(); ++i) at.push_back(i);  // the inertial section
  for (const std::size_t i : at) {
    Bytes b = bytes_;
    b[i] ^= 0x10;
    EXPECT_FALSE(load_error(b).empty()) << "byte " << i;
  }
  Bytes b = bytes_;
  b[bytes_.size() / 2] ^= 1;
  EXPECT_NE(load_error(b).find("checksum"), std::string::npos);
}

// With a valid checksum (a writer's bug, not a disk's), garbage still never crashes or allocates
// a garbage size: every count is bounded by the bytes left.
TEST_F(MapFile, GarbageWithAValidChecksumIsRefusedOrLoadsBounded) {
  int refused = 0, tried = 0;
  for (std::size_t i = 32; i < bytes_.size(); i += bytes_.size() / 301) {
    for (const unsigned char v : {0xFF, 0x00, 0x7F}) {
      Bytes b = bytes_;
      b[i] = v;
      if (b == bytes_) continue;
      fix_checksum(b);
      ++tried;
      refused += load_error(b).empty() ? 0 : 1;
    }
  }
  EXPECT_GT(refused, 0);
  EXPECT_GT(tried, 500);
}

// The inertial section (the last 73 bytes: tag, length, flag, refinements, time, two biases) with
// a valid checksum: what cannot be a run's state is refused by name.
TEST_F(MapFile, ABadInertialStateIsRefused) {
  const std::size_t state = bytes_.size() - (1 + 4 + 8 + 6 * 8);
  Bytes b = bytes_;
  b[state] = 2;  // the flag
  fix_checksum(b);
  EXPECT_NE(load_error(b).find("a flag is 2"), std::string::npos) << load_error(b);
  b = bytes_;
  b[state + 1] = 3;  // refinements
  fix_checksum(b);
  EXPECT_NE(load_error(b).find("3 refinements"), std::string::npos) << load_error(b);
  b = bytes_;
  for (std::size_t i = 0; i < 8; ++i) b[state + 13 + i] = 0xFF;  // the gyro bias' x: a NaN
  fix_checksum(b);
  EXPECT_NE(load_error(b).find("bias is not finite"), std::string::npos) << load_error(b);
  b = bytes_;
  b[state - 12] ^= 0x01;  // the section's tag
  fix_checksum(b);
  EXPECT_NE(load_error(b).find("inertial section"), std::string::npos) << load_error(b);

  InertialMapState bad = inertial_state();
  bad.refinements = 3;
  EXPECT_THROW(save_map(scene_.map, *scene_.ctx, dir_ / "bad-state.map", bad), std::invalid_argument);
  bad = inertial_state();
  bad.bias.accel.y() = std::nan("");
  EXPECT_THROW(save_map(scene_.map, *scene_.ctx, dir_ / "bad-state.map", bad), std::invalid_argument);
  EXPECT_FALSE(fs::exists(dir_ / "bad-state.map"));
}

// A stereo run's map has no inertial section; version-1 files (which never had one) still load.
TEST_F(MapFile, StereoMapsAndVersionOneFilesLoadWithoutAnInertialState) {
  const fs::path stereo = dir_ / "stereo.map";
  save_map(scene_.map, *scene_.ctx, stereo);
  Bytes b = read_bytes(stereo);
  ASSERT_EQ(b[8], 2);
  EXPECT_EQ(b[12], 3) << "three sections";
  EXPECT_EQ(b.size() + 12 + 1 + 4 + 8 + 6 * 8, bytes_.size());
  Map loaded;
  EXPECT_FALSE(load_map(stereo, scene_.ctx, loaded).inertial.has_value());
  EXPECT_EQ(loaded.keyframe_count(), scene_.map.keyframe_count());

  b[8] = 1;  // the same payload is version 1's layout
  const fs::path v1 = dir_ / "v1.map";
  write_bytes(v1, b);
  Map old;
  const MapFileSummary s = load_map(v1, scene_.ctx, old);
  EXPECT_FALSE(s.inertial.has_value());
  EXPECT_EQ(s.keyframes, scene_.map.keyframe_count());
  EXPECT_EQ(s.points, scene_.map.point_count());
  Bytes four = bytes_;
  four[8] = 1;  // version 1 with the inertial section: a version 1 has three sections only
  EXPECT_NE(load_error(four).find("announces 4 sections, version 1 has 3"), std::string::npos) << load_error(four);
}

TEST_F(MapFile, ForeignFileIsNotAMap) {
  cv::Mat image(8, 8, CV_8U, cv::Scalar(100));
  std::vector<unsigned char> png;
  ASSERT_TRUE(cv::imencode(".png", image, png));
  EXPECT_NE(load_error(png).find("not an orbgpu map file"), std::string::npos);
  const std::string text = "# TUM trajectory\n1.0 0 0 0 0 0 0 1\n";
  EXPECT_NE(load_error(Bytes(text.begin(), text.end())).find("not an orbgpu map file"), std::string::npos);
}

TEST_F(MapFile, NewerVersionIsRefusedByName) {
  Bytes b = bytes_;
  b[8] = static_cast<unsigned char>(kMapFormatVersion + 1);
  const std::string e = load_error(b);
  EXPECT_NE(e.find("version " + std::to_string(kMapFormatVersion + 1)), std::string::npos) << e;
  EXPECT_NE(e.find("newer"), std::string::npos) << e;
}

TEST_F(MapFile, AnotherCalibrationIsRefused) {
  FrameContext other = *scene_.ctx;
  other.camera.fx += 1;
  std::string e = load_error(bytes_, std::make_shared<const FrameContext>(other));
  EXPECT_NE(e.find("another calibration"), std::string::npos) << e;
  EXPECT_NE(e.find("fx"), std::string::npos) << e;
  other = *scene_.ctx;
  other.camera.width = 640;
  EXPECT_NE(load_error(bytes_, std::make_shared<const FrameContext>(other)).find("640"), std::string::npos);
  other = *scene_.ctx;
  ExtractorConfig pyramid;
  pyramid.nlevels = 6;
  other.scales = ScaleTables::compute(pyramid);
  EXPECT_NE(load_error(bytes_, std::make_shared<const FrameContext>(other)).find("pyramid"), std::string::npos);
}

TEST_F(MapFile, AFailedSaveKeepsTheExistingFile) {
  const fs::path target = dir_ / "keep.map";
  write_bytes(target, bytes_);
  fs::path partial = target;
  partial += ".partial";
  fs::create_directories(partial);  // the temporary file cannot be created
  MapScene s2;
  build(s2, 8);
  EXPECT_THROW(save_map(s2.map, *s2.ctx, target), MapFileError);
  EXPECT_EQ(read_bytes(target), bytes_);
  EXPECT_THROW(save_map(Map{}, *s2.ctx, dir_ / "empty.map"), MapFileError);
  EXPECT_FALSE(fs::exists(dir_ / "empty.map"));
}

TEST_F(MapFile, LoadingIntoAMapInUseIsRefused) {
  EXPECT_THROW(load_map(file_, scene_.ctx, scene_.map), std::invalid_argument);
}

}  // namespace
}  // namespace orbgpu::slam
