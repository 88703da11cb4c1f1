// A keyframe that tracking made but local mapping has not taken yet when a loop is corrected
// (threaded mode): it must move with the correction, and its new points with it.
#include <algorithm>
#include <memory>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "essential_graph.hpp"
#include "global_bundle_adjustment.hpp"
#include "loop_correction.hpp"
#include "loop_verification.hpp"
#include "orbgpu/place/vocabulary.hpp"
#include "orbgpu/slam/local_mapper.hpp"
#include "orbgpu/slam/map.hpp"
#include "orbgpu/slam/map_point.hpp"
#include "orbgpu/slam/relocalizer.hpp"
#include "observed_keyframe.hpp"
#include "slam_test_support.hpp"

namespace orbgpu::slam {
namespace {

// Old world -> the drifted world the current group (and the queued keyframe) was mapped in.
const Rigid3 kDrift{so3_exp({0.02, 0.06, -0.03}), {0.5, -0.15, 0.25}};

struct QueueScene {
  std::shared_ptr<const FrameContext> ctx = testing::make_context();
  Map map;
  std::vector<KeyFrame*> old_kfs, current_kfs;
  KeyFrame* queued = nullptr;  // made by "tracking", not yet by local mapping
  Rigid3 queued_true;
  std::vector<MapPoint*> queued_points;       // the points tracking created with it
  std::vector<Eigen::Vector3d> queued_truth;  // their true positions
  std::shared_ptr<const place::Vocabulary> vocabulary;
  std::unique_ptr<Relocalizer> database;  // gives the keyframes their bags of words
};

// Keyframes 0-2 at their true poses, 3-4 in the drifted world (local mapping done), then
// keyframe 5 as tracking leaves it: placed in the drifted world, its tracked points linked but
// not observed, its new points created (observed by it alone) and in the map, the keyframe
// itself not yet in the active map and without connections.
void build(QueueScene& s, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> octave(0, 2);
  std::vector<testing::ObservedPoint> obs;
  for (const auto& x : testing::random_scene(500, rng, s.ctx->camera))
    obs.push_back({x, testing::random_descriptor(rng), octave(rng), 0});
  std::vector<testing::ObservedPoint> seen_now = obs;
  for (auto& o : seen_now) o.descriptor = testing::flip_bits(o.descriptor, 4, rng);
  std::vector<MapPoint*> old_points, current_points;
  for (int k = 0; k < 3; ++k) {
    const Rigid3 T{so3_exp({0, 0.02 * k, 0}), {-0.2 * k, 0, 0}};
    s.old_kfs.push_back(testing::add_observed_keyframe(s.map, s.ctx, rng, T, T, obs, old_points, Rigid3{}));
  }
  for (int k = 0; k < 2; ++k) {
    const Rigid3 T{so3_exp({0.01, 0.05 + 0.02 * k, -0.02}), {-0.3 - 0.15 * k, 0.05, 0.1}};
    s.current_kfs.push_back(
        testing::add_observed_keyframe(s.map, s.ctx, rng, T, T * kDrift.inverse(), seen_now, current_points, kDrift));
  }
  testing::register_scene(s.map, *s.ctx);
  std::vector<cv::Mat> descriptors;
  for (const auto& o : obs) descriptors.push_back(o.descriptor);
  place::TrainingParams params;
  params.branching = 10;
  params.depth = 3;
  s.vocabulary = std::make_shared<const place::Vocabulary>(place::Vocabulary::train(descriptors, params));
  s.database = std::make_unique<Relocalizer>(s.map, s.vocabulary);
  for (const auto& kf : s.map.all_keyframes()) s.database->add(*kf);

  s.queued_true = Rigid3{so3_exp({0.01, 0.1, -0.02}), {-0.55, 0.05, 0.1}};
  std::vector<testing::ObservedPoint> seen = seen_now;
  const std::size_t tracked = seen.size();
  for (const auto& x : testing::random_scene(120, rng, s.ctx->camera))
    seen.push_back({s.queued_true.inverse() * x, testing::random_descriptor(rng), octave(rng), 0});
  std::vector<int> index_of;
  const auto id = static_cast<std::int64_t>(s.map.all_keyframes().size());
  Frame f(static_cast<std::uint64_t>(id), id, s.ctx, testing::observe(seen, s.queued_true, *s.ctx, 0.3, rng, index_of, 6.0));
  f.T_cw = s.queued_true * kDrift.inverse();
  KeyFrame* kf = s.map.create_keyframe(f);
  for (std::size_t i = 0; i < seen.size(); ++i) {
    if (index_of[i] < 0) continue;
    if (i < tracked) {
      kf->add_point(current_points[i], index_of[i]);
      continue;
    }
    MapPoint* p = s.map.create_point(kDrift * seen[i].position, kf, seen[i].descriptor);
    p->add_observation(kf, index_of[i]);
    kf->add_point(p, index_of[i]);
    p->update_normal_and_depth(s.ctx->scales);
    s.map.add(p);
    s.queued_points.push_back(p);
    s.queued_truth.push_back(seen[i].position);
  }
  s.queued = kf;
}

double centre_error(const Rigid3& a, const Rigid3& b) { return (a.centre() - b.centre()).norm(); }

double worst_point_error(const QueueScene& s) {
  double worst = 0;
  for (std::size_t i = 0; i < s.queued_points.size(); ++i)
    worst = std::max(worst, (s.queued_points[i]->position - s.queued_truth[i]).norm());
  return worst;
}

// The loop closer's correction with local mapping stopped and `s.queued` in its queue: the
// group moved onto the loop, then the essential graph; `connect` as LoopCloser::close does.
void correct_with_keyframe_queued(QueueScene& s, LocalMapper& mapper, bool connect) {
  mapper.request_stop();
  mapper.wait_until_stopped();
  mapper.insert(s.queued);
  ASSERT_EQ(mapper.queued(), 1);
  std::lock_guard<std::mutex> lock(s.map.mutex());
  if (connect) mapper.connect_queued();
  KeyFrame& current = *s.current_kfs[0];
  const detail::LoopMatch match = detail::verify_loop(current, *s.old_kfs[0]);
  ASSERT_TRUE(match.accepted);
  const detail::LoopCorrection correction = detail::correct_loop(s.map, current, match, false);
  detail::optimize_essential_graph(s.map, correction.graph);
}

TEST(LoopQueue, AQueuedKeyframeAndItsNewPointsMoveWithTheCorrection) {
  QueueScene s;
  build(s, 21);
  ASSERT_GT(centre_error(s.queued->T_cw, s.queued_true), 0.3) << "the queued keyframe starts in the drifted world";
  ASSERT_GT(s.queued_points.size(), 50u);
  LocalMapper mapper(s.map, true);
  correct_with_keyframe_queued(s, mapper, true);
  {
    std::lock_guard<std::mutex> lock(s.map.mutex());
    EXPECT_EQ(s.map.keyframes().count(s.queued), 1u) << "connected: in the active map";
    EXPECT_NE(s.queued->parent, nullptr);
    EXPECT_LT(centre_error(s.queued->T_cw, s.queued_true), 0.03);
    EXPECT_LT(testing::rotation_error_deg(s.queued->T_cw, s.queued_true), 0.3);
    EXPECT_LT(worst_point_error(s), 0.1);
    for (MapPoint* p : s.queued_points) EXPECT_TRUE(p->is_in(s.queued));
  }
  EXPECT_EQ(mapper.queued(), 1) << "it stays queued for the rest of its local mapping";
  mapper.release();
  mapper.flush();
  EXPECT_EQ(mapper.times().keyframes, 1);
  std::lock_guard<std::mutex> lock(s.map.mutex());
  EXPECT_FALSE(s.queued->bad);
  EXPECT_LT(centre_error(s.queued->T_cw, s.queued_true), 0.03) << "local mapping went on in the corrected map";
}

// What the correction alone does (without connect_queued): the queued keyframe is not in the
// active map, so neither the group's move nor the essential graph reaches it or its points.
TEST(LoopQueue, WithoutConnectingTheQueueTheKeyframeKeepsItsDriftedPose) {
  QueueScene s;
  build(s, 21);
  const Rigid3 before = s.queued->T_cw;
  LocalMapper mapper(s.map, true);
  correct_with_keyframe_queued(s, mapper, false);
  std::lock_guard<std::mutex> lock(s.map.mutex());
  EXPECT_EQ(s.queued->T_cw.t, before.t);
  EXPECT_GT(centre_error(s.queued->T_cw, s.queued_true), 0.3);
  EXPECT_GT(worst_point_error(s), 0.3);
}

// A global BA applied while a keyframe waits in local mapping's queue (LoopCloser::global_ba
// connects the queue first): the keyframe follows its spanning-tree parent's correction, and the
// points tracking made with it follow it.
TEST(LoopQueue, AQueuedKeyframeFollowsItsParentThroughAGlobalBa) {
  QueueScene s;
  build(s, 23);
  // A spanning tree as local mapping grows it (each keyframe's parent older than it; the scene's
  // connections were all made at once), which the global BA's apply walks from the root.
  const auto& all = s.map.all_keyframes();
  for (std::size_t k = 1; k + 1 < all.size(); ++k) {
    KeyFrame* kf = all[k].get();
    if (kf->parent) kf->parent->children.erase(kf);
    kf->parent = all[k - 1].get();
    kf->parent->children.insert(kf);
  }
  // The current group off its points by a few centimetres: the global BA moves it back.
  for (KeyFrame* kf : s.current_kfs) kf->T_cw.t += Eigen::Vector3d(0.04, -0.03, 0.02);
  LocalMapper mapper(s.map, true);
  mapper.request_stop();
  mapper.wait_until_stopped();
  mapper.insert(s.queued);
  std::unique_ptr<detail::GlobalBaSnapshot> snapshot;
  {
    std::lock_guard<std::mutex> lock(s.map.mutex());
    snapshot = std::make_unique<detail::GlobalBaSnapshot>(detail::gather_global_ba(s.map, s.old_kfs[0]->id));
  }
  const detail::GlobalBaSolution solution = detail::solve_global_ba(*snapshot, 10, nullptr);
  std::lock_guard<std::mutex> lock(s.map.mutex());
  mapper.connect_queued();
  KeyFrame* parent = s.queued->parent;
  ASSERT_NE(parent, nullptr);
  const Rigid3 parent_before = parent->T_cw, queued_before = s.queued->T_cw;
  const Eigen::Vector3d point_before = s.queued_points.front()->position;
  ASSERT_TRUE(detail::apply_global_ba(s.map, *snapshot, solution));
  ASSERT_GT(centre_error(parent->T_cw, parent_before), 0.01) << "the global BA must move the parent";
  const Rigid3 expected = queued_before * parent_before.inverse() * parent->T_cw;
  EXPECT_LT(centre_error(s.queued->T_cw, expected), 1e-9);
  EXPECT_LT(testing::rotation_error_deg(s.queued->T_cw, expected), 1e-6);
  const Eigen::Vector3d expected_point = s.queued->T_cw.inverse() * (queued_before * point_before);
  EXPECT_LT((s.queued_points.front()->position - expected_point).norm(), 1e-9);
}

// Sequential: the queue is empty at a loop, and connect_queued changes nothing.
TEST(LoopQueue, ConnectingAnEmptyQueueChangesNothing) {
  QueueScene s;
  build(s, 22);
  LocalMapper mapper(s.map, false);
  const std::size_t active = s.map.keyframe_count();
  std::lock_guard<std::mutex> lock(s.map.mutex());
  mapper.connect_queued();
  EXPECT_EQ(s.map.keyframe_count(), active);
  EXPECT_EQ(s.queued->parent, nullptr);
}

}  // namespace
}  // namespace orbgpu::slam
