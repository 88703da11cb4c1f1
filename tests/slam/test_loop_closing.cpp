// Loop verification and correction on a synthetic map: an old group of keyframes with the true
// points, and a current group that sees the same points in a drifted world (its own map points).
#include <algorithm>
#include <numeric>
#include <random>
#include <set>

#include <gtest/gtest.h>

#include "loop_correction.hpp"
#include "loop_snapshot.hpp"
#include "loop_verification.hpp"
#include "orbgpu/place/vocabulary.hpp"
#include "orbgpu/slam/map.hpp"
#include "orbgpu/slam/relocalizer.hpp"
#include "observed_keyframe.hpp"
#include "slam_test_support.hpp"

namespace orbgpu::slam {
namespace {

// Old world -> the drifted world the current group was mapped in.
const Rigid3 kDrift{so3_exp({0.02, 0.06, -0.03}), {0.5, -0.15, 0.25}};

struct LoopScene {
  std::shared_ptr<const FrameContext> ctx = testing::make_context();
  Map map;
  std::vector<KeyFrame*> old_kfs, current_kfs;
  std::vector<Rigid3> current_true;  // true T_cw of the current keyframes
  std::vector<MapPoint*> old_points, current_points;  // index i: point i of obs
  std::vector<testing::ObservedPoint> obs;
  std::shared_ptr<const place::Vocabulary> vocabulary;
  std::unique_ptr<Relocalizer> database;
};

// Keyframes 0-2 (old, true poses) and 3-5 (current, drifted). With `scrambled` the current
// keyframes see the old descriptors at other points' places: bag-of-words matches without a
// consistent geometry, as a look-alike place gives.
void build(LoopScene& s, unsigned seed, bool scrambled) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> octave(0, 2);
  for (const auto& x : testing::random_scene(500, rng, s.ctx->camera))
    s.obs.push_back({x, testing::random_descriptor(rng), octave(rng), 0});
  std::vector<testing::ObservedPoint> seen_now = s.obs;
  if (scrambled) {
    std::vector<std::size_t> perm(s.obs.size());
    std::iota(perm.begin(), perm.end(), 0);
    std::shuffle(perm.begin(), perm.end(), rng);
    for (std::size_t i = 0; i < perm.size(); ++i) seen_now[i].position = s.obs[perm[i]].position;
  }
  for (auto& o : seen_now) o.descriptor = testing::flip_bits(o.descriptor, 4, rng);

  const auto add_keyframe = [&](const Rigid3& T_true, const Rigid3& T_estimate, const std::vector<testing::ObservedPoint>& pts,
                                std::vector<MapPoint*>& map_points, const Rigid3& world_of_points, std::vector<KeyFrame*>& out) {
    out.push_back(testing::add_observed_keyframe(s.map, s.ctx, rng, T_true, T_estimate, pts, map_points, world_of_points));
  };
  for (int k = 0; k < 3; ++k) {
    const Rigid3 T{so3_exp({0, 0.02 * k, 0}), {-0.2 * k, 0, 0}};
    add_keyframe(T, T, s.obs, s.old_points, Rigid3{}, s.old_kfs);
  }
  // Three: the current keyframe and two covisible ones that may confirm a loop.
  for (int k = 0; k < 3; ++k) {
    const Rigid3 T{so3_exp({0.01, 0.05 + 0.02 * k, -0.02}), {-0.3 - 0.15 * k, 0.05, 0.1}};
    s.current_true.push_back(T);
    add_keyframe(T, T * kDrift.inverse(), seen_now, s.current_points, kDrift, s.current_kfs);
  }
  testing::register_scene(s.map, *s.ctx);
  std::vector<cv::Mat> images;
  for (const auto& o : s.obs) images.push_back(o.descriptor);
  place::TrainingParams params;
  params.branching = 10;
  params.depth = 3;
  s.vocabulary = std::make_shared<const place::Vocabulary>(place::Vocabulary::train(images, params));
  s.database = std::make_unique<Relocalizer>(s.map, s.vocabulary);
  for (const auto& kf : s.map.all_keyframes()) s.database->add(*kf);
}

double centre_error(const Rigid3& a, const Rigid3& b) { return (a.centre() - b.centre()).norm(); }

// The look-alike of the room-medium-2 run (issue 22): the old keyframes 0-2 see scene A; the
// current keyframe 3 sees a copy of A (A's descriptors, the positions moved by kLookAlike, as a
// repeated texture elsewhere gives) beside its own scene B, and its covisible keyframes 4-5 see
// only B (no drift: the current group's poses are right). From the current keyframe alone the
// copy is a consistent revisit whose pose is off by the copy's displacement; the covisible
// keyframes, placed by that pose, find nothing of A.
const Rigid3 kLookAlike{so3_exp({0.0, 0.3, 0.0}), {1.1, 0.0, 0.2}};

void build_look_alike(LoopScene& s, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> octave(0, 2);
  for (const auto& x : testing::random_scene(500, rng, s.ctx->camera))
    s.obs.push_back({x, testing::random_descriptor(rng), octave(rng), 0});
  for (int k = 0; k < 3; ++k) {
    const Rigid3 T{so3_exp({0, 0.02 * k, 0}), {-0.2 * k, 0, 0}};
    s.old_kfs.push_back(testing::add_observed_keyframe(s.map, s.ctx, rng, T, T, s.obs, s.old_points, Rigid3{}));
  }
  // The current camera sees the copy kLookAlike * A as the first old keyframe sees A.
  const Rigid3 T_current = s.old_kfs[0]->T_cw * kLookAlike.inverse();
  std::vector<testing::ObservedPoint> own;
  for (const auto& x : testing::random_scene(300, rng, s.ctx->camera))
    own.push_back({T_current.inverse() * x, testing::random_descriptor(rng), octave(rng), 0});
  std::vector<testing::ObservedPoint> seen_now = own;
  for (const auto& o : s.obs)
    seen_now.push_back({kLookAlike * o.position, testing::flip_bits(o.descriptor, 4, rng), o.octave, 0});
  for (int k = 0; k < 3; ++k) {
    const Rigid3 T = Rigid3{so3_exp({0, 0.03 * k, 0}), {0.1 * k, 0, 0}} * T_current;
    s.current_true.push_back(T);
    // Keyframe 3's first 300 points are B, shared with 4 and 5.
    std::vector<MapPoint*>& points = s.current_points;
    s.current_kfs.push_back(testing::add_observed_keyframe(s.map, s.ctx, rng, T, T, k == 0 ? seen_now : own, points,
                                                           Rigid3{}));
  }
  testing::register_scene(s.map, *s.ctx);
  std::vector<cv::Mat> images;
  for (const auto& o : s.obs) images.push_back(o.descriptor);
  for (const auto& o : own) images.push_back(o.descriptor);
  place::TrainingParams params;
  params.branching = 10;
  params.depth = 3;
  s.vocabulary = std::make_shared<const place::Vocabulary>(place::Vocabulary::train(images, params));
  s.database = std::make_unique<Relocalizer>(s.map, s.vocabulary);
  for (const auto& kf : s.map.all_keyframes()) s.database->add(*kf);
}


TEST(LoopVerification, FindsTheRelativePoseOfARevisit) {
  LoopScene s;
  build(s, 5, false);
  KeyFrame& current = *s.current_kfs[0];
  ASSERT_EQ(current.weight(s.old_kfs[0]), 0) << "the current keyframe must not see the old points";
  const detail::LoopMatch match = detail::verify_loop(current, *s.old_kfs[0]);
  EXPECT_TRUE(match.accepted) << match.bow_matches << " bow, " << match.ransac_inliers << " ransac, " << match.inliers;
  EXPECT_GE(match.inliers, 40);
  EXPECT_LT(centre_error(match.T_cw, s.current_true[0]), 0.02);
  EXPECT_LT(testing::rotation_error_deg(match.T_cw, s.current_true[0]), 0.3);
  // Before verification the current pose is off by the drift.
  EXPECT_GT(centre_error(current.T_cw, s.current_true[0]), 0.3);
}

TEST(LoopVerification, RejectsMatchingWordsWithoutAConsistentGeometry) {
  LoopScene s;
  build(s, 6, true);
  const detail::LoopMatch match = detail::verify_loop(*s.current_kfs[0], *s.old_kfs[0]);
  EXPECT_GE(match.bow_matches, 20) << "the look-alike must reach the geometric check";
  EXPECT_FALSE(match.accepted);
  EXPECT_LT(match.inliers, 40);
}

TEST(LoopVerification, ConfirmsARevisitInTheCurrentKeyframesCovisibleKeyframes) {
  LoopScene s;
  build(s, 13, false);
  KeyFrame& current = *s.current_kfs[0];
  ASSERT_EQ(detail::confirming_neighbours(current, 10).size(), 2u);
  const detail::LoopMatch match = detail::verify_loop(current, *s.old_kfs[0]);
  EXPECT_TRUE(match.accepted);
  EXPECT_EQ(match.confirmations, 1);  // counted up to the one needed
  detail::LoopVerificationParams both;
  both.min_confirmations = 2;
  EXPECT_EQ(detail::verify_loop(current, *s.old_kfs[0], both).confirmations, 2);
  // Placed by a wrong pose, the covisible keyframes confirm nothing.
  const Rigid3 wrong = kLookAlike.inverse() * match.T_cw;
  EXPECT_EQ(detail::confirm_loop(current, wrong, detail::verification_group(*s.old_kfs[0]),
                                 detail::confirming_neighbours(current, 10), {}),
            0);
}

// Issue 22: ORB-SLAM2's rule (the current keyframe alone, >= 40 inliers) accepts the look-alike
// with a pose 1.1 m off; ORB-SLAM3's (covisible keyframes confirming as well) refuses it.
TEST(LoopVerification, RefusesALookAlikeThatOnlyTheCurrentKeyframeSees) {
  LoopScene s;
  build_look_alike(s, 14);
  KeyFrame& current = *s.current_kfs[0];
  ASSERT_EQ(current.weight(s.old_kfs[0]), 0);
  ASSERT_EQ(detail::confirming_neighbours(current, 10).size(), 2u);
  detail::LoopVerificationParams current_alone;
  current_alone.min_confirmations = 0;
  const detail::LoopMatch old_rule = detail::verify_loop(current, *s.old_kfs[0], current_alone);
  EXPECT_TRUE(old_rule.accepted) << old_rule.bow_matches << " bow, " << old_rule.ransac_inliers << " ransac, "
                                 << old_rule.inliers;
  EXPECT_GE(old_rule.inliers, 40);
  EXPECT_GT(centre_error(old_rule.T_cw, s.current_true[0]), 0.5) << "the look-alike's pose is wrong";

  const detail::LoopMatch match = detail::verify_loop(current, *s.old_kfs[0]);
  EXPECT_FALSE(match.accepted);
  EXPECT_EQ(match.inliers, old_rule.inliers);
  EXPECT_EQ(match.confirmations, 0);
  detail::LoopVerificationParams both;
  both.min_confirmations = 2;
  EXPECT_EQ(detail::verify_loop(current, *s.old_kfs[0], both).confirmations, 0);
  // The snapshot the threaded closer verifies on refuses it as well.
  detail::LoopSnapshot snapshot(s.map, current, *s.old_kfs[0]);
  EXPECT_FALSE(snapshot.verify().accepted);
}

TEST(LoopCorrection, MovesTheCurrentGroupOntoTheLoopAndFusesItsPoints) {
  LoopScene s;
  build(s, 7, false);
  KeyFrame& current = *s.current_kfs[0];
  KeyFrame& other = *s.current_kfs[1];
  const detail::LoopMatch match = detail::verify_loop(current, *s.old_kfs[0]);
  ASSERT_TRUE(match.accepted);
  const std::uint64_t epoch = s.map.epoch();
  const detail::LoopCorrection c = detail::correct_loop(s.map, current, match, false);
  EXPECT_EQ(s.map.epoch(), epoch + 1);
  EXPECT_LT(centre_error(current.T_cw, s.current_true[0]), 0.02);
  EXPECT_LT(centre_error(other.T_cw, s.current_true[1]), 0.03);  // covisible: moved with it
  EXPECT_EQ(c.graph.corrected.size(), 3u);
  EXPECT_EQ(c.graph.non_corrected.at(&current).t, (s.current_true[0] * kDrift.inverse()).t);
  EXPECT_TRUE(current.loop_edges.count(s.old_kfs[0]));
  EXPECT_TRUE(s.old_kfs[0]->loop_edges.count(&current));
  // The duplicates were replaced by the old points: the current keyframe sees them now, and
  // what it still sees of its own lies near the true positions.
  const std::set<MapPoint*> old(s.old_points.begin(), s.old_points.end());
  int on_old = 0;
  for (MapPoint* p : current.valid_points()) {
    if (old.count(p)) {
      ++on_old;
      continue;
    }
    const auto i = static_cast<std::size_t>(std::find(s.current_points.begin(), s.current_points.end(), p) - s.current_points.begin());
    ASSERT_LT(i, s.obs.size());
    EXPECT_LT((p->position - s.obs[i].position).norm(), 0.05);
  }
  EXPECT_GE(on_old, 40);
  EXPECT_GT(c.fused, 40);
  EXPECT_GT(current.weight(s.old_kfs[0]), 0);
  ASSERT_TRUE(c.graph.new_connections.count(&current));
  EXPECT_TRUE(c.graph.new_connections.at(&current).count(s.old_kfs[0]));
  // A culled loop keyframe would lose the loop: keyframes with loop edges are never culled.
  s.old_kfs[0]->is_root = false;
  s.old_kfs[0]->parent = s.old_kfs[1];
  s.old_kfs[0]->set_bad();
  EXPECT_FALSE(s.old_kfs[0]->bad);
}

TEST(LoopCorrection, FourDofKeepsGravity) {
  LoopScene s;
  build(s, 8, false);
  KeyFrame& current = *s.current_kfs[0];
  const detail::LoopMatch match = detail::verify_loop(current, *s.old_kfs[0]);
  ASSERT_TRUE(match.accepted);
  const detail::LoopCorrection c = detail::correct_loop(s.map, current, match, true);
  EXPECT_LT((c.T_new_old.R * Eigen::Vector3d::UnitZ() - Eigen::Vector3d::UnitZ()).norm(), 1e-12);
  EXPECT_TRUE(c.graph.four_dof);
  // The drift's yaw is removed, its roll and pitch stay.
  const Rigid3 six = match.T_cw.inverse() * c.graph.non_corrected.at(&current);
  EXPECT_GT((six.R * Eigen::Vector3d::UnitZ() - Eigen::Vector3d::UnitZ()).norm(), 1e-3);
}

TEST(LoopVerification, RejectsACorrectionLargerThanTheTravelledDistanceAllows) {
  LoopScene s;
  build(s, 9, false);
  KeyFrame& current = *s.current_kfs[0];
  const detail::LoopMatch match = detail::verify_loop(current, *s.old_kfs[0]);
  ASSERT_TRUE(match.accepted);
  const double travelled = detail::travelled_distance(s.map, s.old_kfs[0]->id, current.id);
  double expected = 0;
  for (std::uint64_t id = 1; id <= current.id; ++id)
    expected += (s.map.all_keyframes()[id]->T_cw.centre() - s.map.all_keyframes()[id - 1]->T_cw.centre()).norm();
  EXPECT_NEAR(travelled, expected, 1e-12);
  const double jump = (match.T_cw.centre() - current.T_cw.centre()).norm();
  ASSERT_GT(jump, 0.3);  // the injected drift
  EXPECT_TRUE(detail::plausible_correction(s.map, current, *s.old_kfs[0], match.T_cw, {jump + 1e-6, 0.0}));
  EXPECT_FALSE(detail::plausible_correction(s.map, current, *s.old_kfs[0], match.T_cw, {jump - 1e-6, 0.0}));
  EXPECT_TRUE(detail::plausible_correction(s.map, current, *s.old_kfs[0], match.T_cw, {0.0, (jump + 1e-6) / travelled}));
  EXPECT_FALSE(detail::plausible_correction(s.map, current, *s.old_kfs[0], match.T_cw, {0.0, (jump - 1e-6) / travelled}));
}

TEST(LoopVerification, MeasuresTheTiltOfTheWorldsCorrection) {
  const Rigid3 current{so3_exp({0.3, -0.2, 0.9}), {1.0, 2.0, 0.5}};
  // The world turned about gravity (z) and shifted: no tilt, whatever the camera's own attitude.
  const Rigid3 yaw{so3_exp({0, 0, 0.7}), {0.4, -0.3, 0.1}};
  EXPECT_LT(detail::correction_tilt(current, current * yaw.inverse()), 1e-12);
  const Rigid3 rolled{so3_exp({0.01, 0, 0.7}), {0.4, -0.3, 0.1}};
  const double tilt = detail::correction_tilt(current, current * rolled.inverse());
  EXPECT_GT(tilt, detail::kMaxLoopTiltRad);
  EXPECT_LT(tilt, 0.011);
  const Rigid3 pitched{so3_exp({0, -0.005, 0}), {0, 0, 0}};
  EXPECT_NEAR(detail::correction_tilt(current, current * pitched.inverse()), 0.005, 1e-9);
}

void expect_same_verification(const detail::LoopMatch& a, const detail::LoopMatch& b) {
  EXPECT_EQ(a.accepted, b.accepted);
  EXPECT_EQ(a.loop, b.loop);
  EXPECT_EQ(a.bow_matches, b.bow_matches);
  EXPECT_EQ(a.ransac_inliers, b.ransac_inliers);
  EXPECT_EQ(a.inliers, b.inliers);
  EXPECT_EQ(a.confirmations, b.confirmations);
  EXPECT_EQ(a.T_cw.R, b.T_cw.R);  // bit for bit: the same arithmetic on the same numbers
  EXPECT_EQ(a.T_cw.t, b.T_cw.t);
  EXPECT_EQ(a.matches, b.matches);  // the map's own points
}

// The loop closer verifies on a copy taken under the map's mutex: it must give what the
// verification on the map itself gives, and stay that after the map changes.
TEST(LoopSnapshot, VerifiesAsTheMapItselfAndIsACopy) {
  for (const bool scrambled : {false, true}) {
    SCOPED_TRACE(scrambled ? "look-alike" : "revisit");
    LoopScene s;
    build(s, scrambled ? 11 : 10, scrambled);
    KeyFrame& current = *s.current_kfs[0];
    KeyFrame& candidate = *s.old_kfs[0];
    const detail::LoopMatch on_map = detail::verify_loop(current, candidate);
    ASSERT_EQ(on_map.accepted, !scrambled);
    ASSERT_GE(on_map.bow_matches, 20);
    detail::LoopSnapshot snapshot(s.map, current, candidate);
    EXPECT_EQ(snapshot.epoch(), s.map.epoch());
    expect_same_verification(snapshot.verify(), on_map);

    // The map moves on (local BA, culling) while the copy is verified: the copy does not see it.
    for (MapPoint* p : s.old_points) p->position += Eigen::Vector3d(0.3, 0, 0);
    for (std::size_t i = 0; i < s.old_points.size(); i += 3) s.old_points[i]->bad = true;
    s.old_kfs[1]->T_cw.t.x() += 0.5;
    expect_same_verification(snapshot.verify(), on_map);
    const detail::LoopMatch moved = detail::verify_loop(current, candidate);
    EXPECT_NE(moved.bow_matches, on_map.bow_matches) << "the change must matter to the verification on the map";
  }
}

TEST(LoopSnapshot, IsStaleOnceTheMapIsCorrected) {
  LoopScene s;
  build(s, 12, false);
  KeyFrame& current = *s.current_kfs[0];
  detail::LoopSnapshot snapshot(s.map, current, *s.old_kfs[0]);
  const detail::LoopMatch match = snapshot.verify();
  ASSERT_TRUE(match.accepted);
  detail::correct_loop(s.map, current, match, false);
  EXPECT_NE(snapshot.epoch(), s.map.epoch());
}

}  // namespace
}  // namespace orbgpu::slam
