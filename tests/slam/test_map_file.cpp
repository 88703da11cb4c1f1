// Map files (map_file.hpp): a synthetic map saved, loaded and saved again byte for byte; bad
// files (missing, empty, truncated, corrupt, foreign, newer, another calibration) are clear
// errors that leave the map empty; a failed save keeps the file it would have replaced. The
// stereo-inertial IMU chain (version 3) comes back as saved and feeds inertial local BA.
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <functional>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "inertial_ba_terms.hpp"
#include "orbgpu/slam/imu_preintegration.hpp"
#include "orbgpu/slam/keyframe.hpp"
#include "orbgpu/slam/local_bundle_adjustment.hpp"
#include "orbgpu/slam/map.hpp"
#include "orbgpu/slam/map_file.hpp"
#include "orbgpu/slam/map_point.hpp"
#include "slam_test_support.hpp"

namespace orbgpu::slam {
namespace {

namespace fs = std::filesystem;
using Bytes = std::vector<unsigned char>;

// The IMU preintegrated over `seconds` of a 200 Hz stream of smooth made-up samples (the
// interval's ends fall between samples, so both are interpolated).
ImuPreintegration preintegrated(std::mt19937& rng, double seconds, ImuIntegration scheme) {
  std::uniform_real_distribution<double> phase(0, 6.28);
  const double a = phase(rng), b = phase(rng);
  ImuMeasurements samples;
  for (int i = 0; i * 0.005 < seconds + 0.01; ++i) {
    const double t = i * 0.005;
    ImuMeasurement m;
    m.timestamp_ns = static_cast<std::int64_t>(i) * 5'000'000;
    m.gyro = {0.2 * std::sin(3 * t + a), 0.1 * std::cos(2 * t + b), 0.05};
    m.accel = {0.5 * std::sin(4 * t + b), 0.3 * std::cos(t + a), 9.81 + 0.2 * std::sin(5 * t)};
    samples.push_back(m);
  }
  ImuBias bias;
  bias.gyro = {0.001, -0.002, 0.0005};
  bias.accel = {0.01, 0.02, -0.03};
  return ImuPreintegration::from_samples(samples, 2'000'000, static_cast<std::int64_t>(seconds * 1e9) + 2'000'000, bias,
                                         ImuNoise{}, scheme);
}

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
    kf->has_nav = k > 0;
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
  // The inertial chain: keyframe 1 follows the root with no IMU between them (as after a
  // relocalization), 2 and 3 with the IMU preintegrated from the one before; 3's interval was
  // re-integrated at a newer bias and appended to, as local BA and culling do.
  for (int k = 1; k < 4; ++k) {
    kfs[static_cast<std::size_t>(k)]->previous = kfs[static_cast<std::size_t>(k - 1)];
    kfs[static_cast<std::size_t>(k - 1)]->next = kfs[static_cast<std::size_t>(k)];
  }
  kfs[2]->imu_from_previous = std::make_shared<ImuPreintegration>(preintegrated(rng, 0.3, ImuIntegration::OrbSlam3));
  auto third = std::make_shared<ImuPreintegration>(preintegrated(rng, 0.2, ImuIntegration::MidRotation));
  ImuBias newer;
  newer.gyro = {0.004, 0.001, -0.002};
  newer.accel = {-0.05, 0.01, 0.02};
  third->reintegrate(newer);
  third->append(preintegrated(rng, 0.1, ImuIntegration::MidRotation));
  kfs[3]->imu_from_previous = std::move(third);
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

// The offset of the section with `tag` (a u32, little-endian) in a map file's bytes.
std::size_t section_at(const Bytes& b, std::uint32_t tag) {
  const auto le = [&b](std::size_t at, int n) {
    std::uint64_t v = 0;
    for (int i = 0; i < n; ++i) v |= static_cast<std::uint64_t>(b.at(at + static_cast<std::size_t>(i))) << (8 * i);
    return v;
  };
  for (std::size_t at = 32; at + 12 <= b.size(); at += 12 + le(at + 4, 8))
    if (le(at, 4) == tag) return at;
  ADD_FAILURE() << "no section " << tag;
  return b.size();
}
constexpr std::uint32_t kInertialSection = 0x20554d49;  // "IMU "
constexpr std::uint32_t kChainSection = 0x4e484349;     // "ICHN"

// `bytes` as a version-2 writer wrote them: without the IMU chain, four sections.
Bytes as_version_two(const Bytes& bytes) {
  Bytes b(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(section_at(bytes, kChainSection)));
  b[8] = 2;
  b[12] = 4;
  const std::uint64_t payload = b.size() - 32;
  for (int i = 0; i < 8; ++i) b[16 + static_cast<std::size_t>(i)] = static_cast<unsigned char>(payload >> (8 * i));
  fix_checksum(b);
  return b;
}

void expect_same_preintegration(const ImuPreintegration& a, const ImuPreintegration& b) {
  const ImuPreintegration::Stored x = a.stored(), y = b.stored();
  EXPECT_EQ(x.bias.gyro, y.bias.gyro);
  EXPECT_EQ(x.bias.accel, y.bias.accel);
  EXPECT_EQ(x.noise.rate_hz, y.noise.rate_hz);
  EXPECT_EQ(x.noise.accel_random_walk, y.noise.accel_random_walk);
  EXPECT_EQ(x.scheme, y.scheme);
  EXPECT_EQ(x.samples_inside, y.samples_inside);
  EXPECT_EQ(x.largest_gap_s, y.largest_gap_s);
  EXPECT_EQ(a.report().gap_limit_s, b.report().gap_limit_s);
  ASSERT_EQ(x.steps.size(), y.steps.size());
  for (std::size_t i = 0; i < x.steps.size(); ++i) {
    EXPECT_EQ(x.steps[i].accel, y.steps[i].accel) << i;
    EXPECT_EQ(x.steps[i].gyro, y.steps[i].gyro) << i;
    EXPECT_EQ(x.steps[i].dt, y.steps[i].dt) << i;
  }
  EXPECT_EQ(x.dt, y.dt);
  EXPECT_EQ(x.dR, y.dR);
  EXPECT_EQ(x.dV, y.dV);
  EXPECT_EQ(x.dP, y.dP);
  EXPECT_EQ(x.JRg, y.JRg);
  EXPECT_EQ(x.JVg, y.JVg);
  EXPECT_EQ(x.JVa, y.JVa);
  EXPECT_EQ(x.JPg, y.JPg);
  EXPECT_EQ(x.JPa, y.JPa);
  EXPECT_EQ(x.C, y.C);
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

// The inertial chain comes back as saved: each keyframe's previous and next one, and the IMU
// preintegrated between them bit for bit (steps, deltas, Jacobians, covariance, report).
TEST_F(MapFile, TheImuChainRoundTrips) {
  Map loaded;
  load_map(file_, scene_.ctx, loaded);
  ASSERT_EQ(loaded.keyframe_count(), 4u);
  auto a = scene_.map.keyframes().begin();
  int measured = 0;
  for (const KeyFrame* b : loaded.keyframes()) {
    const KeyFrame* orig = *a++;
    EXPECT_EQ(b->previous ? b->previous->id : 99, orig->previous ? orig->previous->id : 99) << b->id;
    EXPECT_EQ(b->next ? b->next->id : 99, orig->next ? orig->next->id : 99) << b->id;
    ASSERT_EQ(b->imu_from_previous == nullptr, orig->imu_from_previous == nullptr) << b->id;
    EXPECT_EQ(b->nav.R_wb, orig->nav.R_wb);
    EXPECT_EQ(b->nav.bias.gyro, orig->nav.bias.gyro);
    if (!b->imu_from_previous) continue;
    ++measured;
    expect_same_preintegration(*b->imu_from_previous, *orig->imu_from_previous);
    // Re-integration (which needs the steps) gives what the original gives.
    ImuBias moved = b->imu_from_previous->linearization_bias();
    moved.gyro.x() += 0.02;
    ImuPreintegration x = *b->imu_from_previous, y = *orig->imu_from_previous;
    x.reintegrate(moved);
    y.reintegrate(moved);
    expect_same_preintegration(x, y);
  }
  EXPECT_EQ(measured, 2);
  EXPECT_EQ(loaded.keyframes().rbegin().operator*()->imu_from_previous->scheme(), ImuIntegration::MidRotation);
}

// Inertial local BA over a loaded map: a keyframe made after the load, following the newest
// loaded one, gets the same inertial edges over the loaded keyframes as the saved map had, and
// its own across the load boundary.
TEST_F(MapFile, InertialLocalBaUsesTheLoadedChain) {
  const auto inertial_links = [](KeyFrame* kf) {
    LocalBundleAdjustment ba(kf, 10);
    const detail::InertialBaTerms terms(ba.keyframes(), ba.optimized_keyframes(), kf->ctx->imu.T_bc);
    return terms.links();
  };
  KeyFrame* saved_newest = *scene_.map.keyframes().rbegin();
  const int saved_links = inertial_links(saved_newest);
  EXPECT_EQ(saved_links, 2);  // 1 -> 2 and 2 -> 3; the root has no navigation state

  Map loaded;
  load_map(file_, scene_.ctx, loaded);
  KeyFrame* newest = *loaded.keyframes().rbegin();
  EXPECT_EQ(inertial_links(newest), saved_links);
  Map v2;
  write_bytes(dir_ / "v2.map", as_version_two(bytes_));
  load_map(dir_ / "v2.map", scene_.ctx, v2);
  EXPECT_EQ(inertial_links(*v2.keyframes().rbegin()), 0) << "a version-2 file has no chain";

  Frame f(1000, newest->timestamp_ns + 100, scene_.ctx, newest->features);
  f.T_cw = newest->T_cw;
  KeyFrame* after = loaded.create_keyframe(f);
  after->points = newest->points;  // the same view: covisible with the loaded keyframes
  for (std::size_t i = 0; i < after->points.size(); ++i)
    if (after->points[i]) after->points[i]->add_observation(after, static_cast<int>(i));
  after->has_nav = true;
  after->nav = newest->nav;
  after->previous = newest;
  newest->next = after;
  std::mt19937 rng(3);
  after->imu_from_previous = std::make_shared<ImuPreintegration>(preintegrated(rng, 0.2, ImuIntegration::OrbSlam3));
  loaded.add(after);
  after->update_connections();
  EXPECT_EQ(inertial_links(after), saved_links + 1);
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
  const std::size_t inertial = section_at(bytes_, kInertialSection), chain = section_at(bytes_, kChainSection);
  for (std::size_t n = inertial; n < chain + 100; ++n) cuts.push_back(n);  // the inertial state, the chain's start
  for (std::size_t n = chain; n < bytes_.size(); n += 233) cuts.push_back(n);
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
  const std::size_t inertial = section_at(bytes_, kInertialSection), chain = section_at(bytes_, kChainSection);
  for (std::size_t i = inertial; i < chain + 60; ++i) at.push_back(i);  // the inertial state, the chain's start
  for (std::size_t i = chain; i < bytes_.size(); i += 233) at.push_back(i);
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

// The inertial section (73 bytes: tag, length, flag, refinements, time, two biases) with a valid
// checksum: what cannot be a run's state is refused by name.
TEST_F(MapFile, ABadInertialStateIsRefused) {
  const std::size_t state = section_at(bytes_, kInertialSection) + 12;
  ASSERT_EQ(state + 1 + 4 + 8 + 6 * 8, section_at(bytes_, kChainSection));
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

// Every field of the IMU chain, corrupted with a valid checksum (a writer's bug, not a disk's),
// or cut short, is refused with a message that names the keyframe and what is wrong.
TEST_F(MapFile, ABadImuChainIsRefusedByName) {
  const std::size_t chain = section_at(bytes_, kChainSection);
  const std::size_t entries = chain + 12 + 4;            // after the tag, the length and the count
  const std::size_t second = entries + 9 + 9;            // keyframe 2: previous, flag, preintegration
  const std::size_t pre = second + 9;
  const std::size_t steps = pre + 48 + 40 + 1 + 4 + 8 + 8 + 72 + 48 + 5 * 72 + 225 * 8;
  const std::size_t third = steps + 4 + 56 * (bytes_[steps] + 256u * bytes_[steps + 1]);  // keyframe 3's entry
  const auto le = [](Bytes& b, std::size_t at, std::uint64_t v, int n) {
    for (int i = 0; i < n; ++i) b[at + static_cast<std::size_t>(i)] = static_cast<unsigned char>(v >> (8 * i));
  };
  const auto f64_at = [&](Bytes& b, std::size_t at) {
    double v = 0;
    std::uint64_t bits = 0;
    for (int i = 0; i < 8; ++i) bits |= static_cast<std::uint64_t>(b[at + static_cast<std::size_t>(i)]) << (8 * i);
    std::memcpy(&v, &bits, sizeof v);
    return v;
  };
  const auto set_f64 = [&](Bytes& b, std::size_t at, double v) {
    std::uint64_t bits = 0;
    std::memcpy(&bits, &v, sizeof v);
    le(b, at, bits, 8);
  };
  {
    Bytes b = bytes_;
    ASSERT_EQ(b[entries + 8 + 9], 0u) << "keyframe 1 has no measurement";
    ASSERT_EQ(b[second + 8], 1u) << "keyframe 2 has one";
    ASSERT_EQ(b[third], 2u) << "keyframe 3 follows keyframe 2";
    ASSERT_EQ(b[third + 8], 1u) << "with a measurement";
    ASSERT_NEAR(f64_at(b, steps + 4 + 48), 0.003, 1e-12) << "the first step: 2 ms to 5 ms";
  }
  struct Case {
    const char* what;
    std::function<void(Bytes&)> corrupt;
    std::string expected;
  };
  const double nan = std::nan("");
  const std::vector<Case> cases = {
      {"count", [&](Bytes& b) { le(b, chain + 12, 5, 4); }, "the IMU chain has 5 keyframes, the map 4"},
      {"previous not earlier", [&](Bytes& b) { le(b, second, 2, 8); }, "keyframe 2 of the IMU chain follows keyframe 2, which is not an earlier one"},
      {"previous taken", [&](Bytes& b) { le(b, second, 0, 8); }, "keyframe 2 of the IMU chain follows keyframe 0, which another keyframe follows"},
      {"flag", [&](Bytes& b) { b[entries + 8 + 9] = 2; }, "keyframe 1 of the IMU chain: a flag is 2"},
      {"measured root", [&](Bytes& b) { b[entries + 8] = 1; }, "keyframe 0 of the IMU chain has an IMU preintegration but no previous keyframe"},
      {"bias", [&](Bytes& b) { set_f64(b, pre, nan); }, "the IMU preintegration of keyframe 2 (from keyframe 1) is invalid (IMU preintegration: the bias is not finite)"},
      {"noise", [&](Bytes& b) { set_f64(b, pre + 48, 0); }, "keyframe 2 (from keyframe 1) is invalid (IMU noise: rate_hz must be positive and finite)"},
      {"noise walk", [&](Bytes& b) { set_f64(b, pre + 48 + 32, -1); }, "accelerometer_random_walk must be positive"},
      {"scheme", [&](Bytes& b) { b[pre + 88] = 7; }, "keyframe 2 (from keyframe 1) has integration scheme 7 (0 or 1)"},
      {"samples", [&](Bytes& b) { le(b, pre + 89, 0xFFFFFFFFu, 4); }, "a negative sample count"},
      {"gap", [&](Bytes& b) { set_f64(b, pre + 93, nan); }, "the largest gap is not a finite duration"},
      {"dt", [&](Bytes& b) { set_f64(b, pre + 101, 2 * f64_at(b, pre + 101)); }, "the stored interval length is not what its steps integrate to"},
      {"dR", [&](Bytes& b) { set_f64(b, pre + 109, f64_at(b, pre + 109) - 0.01); }, "the stored rotation delta is not"},
      {"dV", [&](Bytes& b) { set_f64(b, pre + 181, f64_at(b, pre + 181) + 0.01); }, "the stored velocity delta is not"},
      {"dP", [&](Bytes& b) { set_f64(b, pre + 205 + 16, f64_at(b, pre + 205 + 16) * 1.001); }, "the stored position delta is not"},
      {"JRg", [&](Bytes& b) { set_f64(b, pre + 229, f64_at(b, pre + 229) + 0.01); }, "the stored bias Jacobian is not"},
      {"JPa", [&](Bytes& b) { set_f64(b, pre + 229 + 4 * 72 + 64, f64_at(b, pre + 229 + 4 * 72 + 64) + 0.01); }, "the stored bias Jacobian is not"},
      {"covariance", [&](Bytes& b) { set_f64(b, pre + 589, 2 * f64_at(b, pre + 589)); }, "the stored covariance is not"},
      {"covariance NaN", [&](Bytes& b) { set_f64(b, pre + 589 + 8 * 100, nan); }, "the stored covariance is not"},
      {"step count", [&](Bytes& b) { le(b, steps, 0x7FFFFFFFu, 4); }, "its steps: IMU step count 2147483647 does not fit"},
      {"step dt", [&](Bytes& b) { set_f64(b, steps + 4 + 48, -0.003); }, "the step dt must be positive and finite"},
      {"step accel", [&](Bytes& b) { set_f64(b, steps + 4, nan); }, "a measurement is not finite"},
      {"one step less", [&](Bytes& b) { le(b, steps, b[steps] - 1u, 1); }, "is not what its steps integrate to"},
      {"tag", [&](Bytes& b) { b[chain] ^= 0x01; }, "expected the IMU chain section"},
  };
  for (const Case& c : cases) {
    Bytes b = bytes_;
    c.corrupt(b);
    fix_checksum(b);
    const std::string e = load_error(b);
    EXPECT_NE(e.find(c.expected), std::string::npos) << c.what << ": " << e;
  }
  // Cut short inside the chain (the section's length and the payload's agree): the message names
  // the keyframe, and inside a preintegration the field.
  std::vector<std::pair<std::size_t, std::string>> cuts = {
      {entries - 2, "ends inside"},
      {entries + 3, "IMU chain link count 4 does not fit the 3 bytes left"},
      {third + 3, "keyframe 3 of the IMU chain: ends inside a 64-bit value"},
      {third + 8, "keyframe 3 of the IMU chain: ends inside a byte"},
      {third + 9 + 70, "the IMU preintegration of keyframe 3 (from keyframe 2), its noise model: ends inside"},
      {pre + 10, "the IMU preintegration of keyframe 2 (from keyframe 1), its linearization bias: ends inside"},
      {pre + 60, "its noise model: ends inside"},
      {pre + 150, "its deltas: ends inside"},
      {pre + 300, "its bias Jacobians: ends inside"},
      {pre + 1000, "its covariance: ends inside"},
      {steps + 2, "its steps: ends inside"},
      {steps + 4 + 30, "its steps: IMU step count"},
  };
  for (const auto& [at, expected] : cuts) {
    Bytes b(bytes_.begin(), bytes_.begin() + static_cast<std::ptrdiff_t>(at));
    le(b, chain + 4, b.size() - chain - 12, 8);
    le(b, 16, b.size() - 32, 8);
    fix_checksum(b);
    const std::string e = load_error(b);
    EXPECT_NE(e.find(expected), std::string::npos) << at - chain << ": " << e;
  }
}

// A stereo run's map has no inertial section; version-1 files (which never had one) still load.
TEST_F(MapFile, StereoMapsAndVersionOneFilesLoadWithoutAnInertialState) {
  const fs::path stereo = dir_ / "stereo.map";
  save_map(scene_.map, *scene_.ctx, stereo);
  Bytes b = read_bytes(stereo);
  ASSERT_EQ(b[8], kMapFormatVersion);
  EXPECT_EQ(b[12], 3) << "three sections";
  EXPECT_EQ(bytes_[12], 5) << "five sections";
  EXPECT_EQ(b.size(), section_at(bytes_, kInertialSection)) << "the stereo-inertial file without its last two sections";
  Map loaded;
  EXPECT_FALSE(load_map(stereo, scene_.ctx, loaded).inertial.has_value());
  EXPECT_EQ(loaded.keyframe_count(), scene_.map.keyframe_count());
  for (const KeyFrame* kf : loaded.keyframes()) {
    EXPECT_EQ(kf->previous, nullptr);
    EXPECT_EQ(kf->imu_from_previous, nullptr);
  }

  b[8] = 1;  // the same payload is version 1's layout
  const fs::path v1 = dir_ / "v1.map";
  write_bytes(v1, b);
  Map old;
  const MapFileSummary s = load_map(v1, scene_.ctx, old);
  EXPECT_FALSE(s.inertial.has_value());
  EXPECT_EQ(s.keyframes, scene_.map.keyframe_count());
  EXPECT_EQ(s.points, scene_.map.point_count());
  Bytes five = bytes_;
  five[8] = 1;  // version 1 with the inertial sections: a version 1 has three sections only
  EXPECT_NE(load_error(five).find("announces 5 sections, version 1 has 3"), std::string::npos) << load_error(five);
  five[8] = 2;  // version 2 never had the chain
  EXPECT_NE(load_error(five).find("announces 5 sections, version 2 has 3 or 4"), std::string::npos) << load_error(five);
  Bytes four = as_version_two(bytes_);
  four[8] = 3;  // version 3 writes the inertial state with its chain
  fix_checksum(four);
  EXPECT_NE(load_error(four).find("announces 4 sections, version 3 has 3 or 5"), std::string::npos) << load_error(four);
}

// A version-2 file (the inertial state, no chain) loads as before: the state, no chain.
TEST_F(MapFile, VersionTwoFilesLoadTheInertialStateWithoutTheChain) {
  const fs::path v2 = dir_ / "v2.map";
  write_bytes(v2, as_version_two(bytes_));
  Map loaded;
  const MapFileSummary s = load_map(v2, scene_.ctx, loaded);
  ASSERT_TRUE(s.inertial.has_value());
  expect_same_state(*s.inertial, inertial_state());
  EXPECT_EQ(s.keyframes, scene_.map.keyframe_count());
  for (const KeyFrame* kf : loaded.keyframes()) {
    EXPECT_EQ(kf->previous, nullptr);
    EXPECT_EQ(kf->next, nullptr);
    EXPECT_EQ(kf->imu_from_previous, nullptr);
  }
  // Saved again, it is a version-3 file with the chain that the keyframes have (none).
  save_map(loaded, *scene_.ctx, dir_ / "v3.map", s.inertial);
  const Bytes v3 = read_bytes(dir_ / "v3.map");
  EXPECT_EQ(v3[8], kMapFormatVersion);
  EXPECT_EQ(v3[12], 5);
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
