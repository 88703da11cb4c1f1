// After --load-map a run holds keyframes of two recordings, whose timestamps are two clocks: the
// loaded map's and the run's own. Keyframe culling's 0.5 s rule and the inertial refinements'
// timer must not compare them, whether the run's clock lies far before or after the map's.
#include <cstdint>
#include <memory>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "inertial_mapping.hpp"
#include "orbgpu/slam/local_mapper.hpp"
#include "orbgpu/slam/map.hpp"
#include "orbgpu/slam/map_point.hpp"
#include "orbgpu/slam/tracker.hpp"
#include "slam_test_support.hpp"

namespace orbgpu::slam {
namespace {

constexpr std::int64_t kSecond = 1'000'000'000;
constexpr std::int64_t kMapClock = 1000 * kSecond;  // the loaded map's recording starts here

// A keyframe at `T` seeing `points` (created with the first keyframe), with its observations,
// at time `t_ns`; linked after `previous` in the inertial chain (no IMU between them).
KeyFrame* add_keyframe(Map& map, const std::shared_ptr<const FrameContext>& ctx, std::mt19937& rng, const Rigid3& T,
                       std::int64_t t_ns, const std::vector<testing::ObservedPoint>& points,
                       std::vector<MapPoint*>& map_points, KeyFrame* previous) {
  std::vector<int> index_of;
  const auto id = map.all_keyframes().size();
  Frame f(id, t_ns, ctx, testing::observe(points, T, *ctx, 0.3, rng, index_of, 6.0));
  f.T_cw = T;
  KeyFrame* kf = map.create_keyframe(f);
  kf->is_root = id == 0;
  if (id > 0) kf->parent = map.all_keyframes().front().get();
  if (map_points.empty())
    for (const auto& o : points) map_points.push_back(map.create_point(o.position, kf, o.descriptor));
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (index_of[i] < 0) continue;
    map_points[i]->add_observation(kf, index_of[i]);
    kf->add_point(map_points[i], index_of[i]);
  }
  kf->previous = previous;
  if (previous) previous->next = kf;
  return kf;
}

// Loaded keyframes 0-3, 0.1 s apart on the map's clock, and this run's keyframes 4 and 5, 0.1 s
// apart on a clock `run_clock_ns` away: all see the same points at the same scale, so every one
// but the root is redundant. Local mapping (sequential) maps keyframe 5 and culls.
struct CullingRun {
  std::unique_ptr<Map> map = std::make_unique<Map>();
  std::vector<KeyFrame*> kfs;
};

CullingRun map_across_recordings(std::int64_t run_clock_ns, bool tell_loaded) {
  auto ctx = testing::make_context();
  CullingRun run;
  Map& map = *run.map;
  std::mt19937 rng(31);
  std::vector<testing::ObservedPoint> obs;
  for (const auto& x : testing::random_scene(300, rng, ctx->camera)) obs.push_back({x, testing::random_descriptor(rng), 0, 0});
  std::vector<MapPoint*> points;
  KeyFrame* previous = nullptr;
  for (int k = 0; k < 6; ++k) {
    const Rigid3 T{so3_exp({0, 0.01 * k, 0}), {-0.05 * k, 0, 0}};
    const std::int64_t t = k < 4 ? kMapClock + k * kSecond / 10 : run_clock_ns + (k - 4) * kSecond / 10;
    previous = add_keyframe(map, ctx, rng, T, t, obs, points, previous);
    run.kfs.push_back(previous);
  }
  for (MapPoint* p : points) {
    p->update_normal_and_depth(ctx->scales);
    map.add(p);
  }
  for (int k = 0; k < 5; ++k) {
    run.kfs[static_cast<std::size_t>(k)]->update_connections();
    map.add(run.kfs[static_cast<std::size_t>(k)]);
  }
  LocalMapper mapper(map, false);
  mapper.set_inertial_chain(0.5);
  if (tell_loaded) mapper.set_loaded_keyframes(4);
  mapper.insert(run.kfs[5]);
  return run;
}

TEST(LoadedMapClock, CullingKeepsTheKeyframesWhereTheRecordingsMeet) {
  for (const std::int64_t run_clock : {kSecond, kMapClock + 1'000'000 * kSecond}) {
    SCOPED_TRACE(run_clock < kMapClock ? "the run's clock before the map's" : "the run's clock after the map's");
    const CullingRun run = map_across_recordings(run_clock, true);
    // Keyframe 3 (the map's last, before this run's 4) and 4 (after the map's 3): their chain
    // neighbours are of two recordings.
    EXPECT_FALSE(run.kfs[3]->bad);
    EXPECT_FALSE(run.kfs[4]->bad);
    // Within one recording the 0.5 s rule applies as before: keyframe 1's neighbours are 0.2 s apart.
    EXPECT_TRUE(run.kfs[1]->bad) << "the redundant keyframe inside the loaded map is culled";
  }
}

TEST(LoadedMapClock, WithoutTheLoadedCountAnEarlierRunClockLetsCullingJoinTheRecordings) {
  // What the rule did before: the run's keyframes 0.1 s after t = 1 s look closer than 0.5 s to
  // the map's at t = 1000 s (a negative gap), so the junction is culled.
  const CullingRun run = map_across_recordings(kSecond, false);
  EXPECT_TRUE(run.kfs[3]->bad || run.kfs[4]->bad);
}

// The inertial refinements' timer after a restored initialization: the map was initialized 2 s
// before its newest keyframe, so the first refinement is due 3 s into this run.
struct RefinementRig {
  std::shared_ptr<const FrameContext> ctx = testing::make_context();
  Map map;
  std::vector<KeyFrame*> run_kfs;
  SlamConfig config = [] {
    SlamConfig c;
    c.sequential = true;
    c.inertial = true;
    return c;
  }();
  Tracker tracker{map, config};
  LocalMapper mapper{map, false};
  detail::InertialMapping inertial{map, tracker, mapper, config};

  KeyFrame* keyframe_at(std::int64_t t_ns) {
    std::mt19937 rng(7);
    std::vector<testing::ObservedPoint> none;
    std::vector<MapPoint*> points;
    return add_keyframe(map, ctx, rng, Rigid3{}, t_ns, none, points, nullptr);
  }
};

TEST(LoadedMapClock, RefinementsCountTimeFromTheNewestLoadedKeyframeOnThisRunsClock) {
  for (const std::int64_t run_clock : {kSecond, kMapClock + 1'000'000 * kSecond}) {
    SCOPED_TRACE(run_clock < kMapClock ? "the run's clock before the map's" : "the run's clock after the map's");
    RefinementRig rig;
    for (int k = 0; k < 3; ++k) rig.map.add(rig.keyframe_at(kMapClock + k * kSecond));
    rig.inertial.restore(kMapClock, 0);  // initialized at the first loaded keyframe, 2 s before the newest
    rig.inertial.on_keyframe(rig.keyframe_at(run_clock));
    rig.inertial.on_keyframe(rig.keyframe_at(run_clock + 2 * kSecond));
    EXPECT_EQ(rig.inertial.refinements(), 0) << "4 s after the initialization: no refinement yet";
    rig.inertial.on_keyframe(rig.keyframe_at(run_clock + 3 * kSecond));
    EXPECT_EQ(rig.inertial.refinements(), 1) << "5 s after it: the first refinement";
    rig.inertial.on_keyframe(rig.keyframe_at(run_clock + 12 * kSecond));
    EXPECT_EQ(rig.inertial.refinements(), 1);
    rig.inertial.on_keyframe(rig.keyframe_at(run_clock + 13 * kSecond));
    EXPECT_EQ(rig.inertial.refinements(), 2) << "15 s after it: the second";
    EXPECT_EQ(rig.inertial.initialized_at_ns(), run_clock - 2 * kSecond) << "on this run's clock now";
  }
}

}  // namespace
}  // namespace orbgpu::slam
