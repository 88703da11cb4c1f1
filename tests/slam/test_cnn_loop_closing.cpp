// The loop closer with a CNN global descriptor (--place-recognition cnn) on a synthetic loop:
// an old group of keyframes at place A, then keyframes elsewhere (the last few of them look
// like A but share no geometry with it: aliasing within the last delta keyframes), then a
// current group back at A in a drifted world. The tiny model of tiny_vpr_model.hpp describes the
// keyframes' images; the retriever with the adaptive gate finds the old group and the BoW
// verification chain accepts the loop.
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "loop_closer_seams.hpp"
#include "orbgpu/place/adaptive_gate.hpp"
#include "orbgpu/place/vocabulary.hpp"
#include "orbgpu/slam/local_mapper.hpp"
#include "orbgpu/slam/loop_closer.hpp"
#include "orbgpu/slam/map.hpp"
#include "orbgpu/slam/map_point.hpp"
#include "orbgpu/slam/relocalizer.hpp"
#include "orbgpu/slam/tracker.hpp"
#include "orbgpu/vpr/network.hpp"
#include "observed_keyframe.hpp"
#include "slam_test_support.hpp"
#include "tiny_vpr_model.hpp"

namespace orbgpu::slam {
namespace {

constexpr int kOld = 3, kElsewhere = 30, kLookAlikes = 4, kCurrent = 4;
constexpr std::size_t kDelta = 20;
const Rigid3 kDrift{so3_exp({0.02, 0.06, -0.03}), {0.5, -0.15, 0.25}};

struct CnnLoopScene {
  std::shared_ptr<const FrameContext> ctx = testing::make_context();
  Map map;
  std::vector<KeyFrame*> keyframes;  // in id order
  std::vector<Rigid3> current_true;
  std::shared_ptr<const place::Vocabulary> vocabulary;
};

bool is_current(std::uint64_t id) { return id >= kOld + kElsewhere; }
bool is_old(std::uint64_t id) { return id < kOld; }

void build(CnnLoopScene& s, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> octave(0, 2);
  std::vector<testing::ObservedPoint> place_a;
  for (const auto& x : testing::random_scene(500, rng, s.ctx->camera))
    place_a.push_back({x, testing::random_descriptor(rng), octave(rng), 0});
  std::vector<testing::ObservedPoint> seen_again = place_a;
  for (auto& o : seen_again) o.descriptor = testing::flip_bits(o.descriptor, 4, rng);
  constexpr std::uint32_t kPlaceA = 1000;

  std::vector<MapPoint*> current_points;
  const auto add_keyframe = [&](const Rigid3& T_true, const Rigid3& T_estimate, const std::vector<testing::ObservedPoint>& pts,
                                std::vector<MapPoint*>& map_points, const Rigid3& world_of_points, std::uint32_t image) {
    KeyFrame* kf = testing::add_observed_keyframe(s.map, s.ctx, rng, T_true, T_estimate, pts, map_points, world_of_points);
    kf->place_image = testing::blocks_image(image, rng);
    s.keyframes.push_back(kf);
  };
  std::vector<MapPoint*> old_points;
  for (int k = 0; k < kOld; ++k) {
    const Rigid3 T{so3_exp({0, 0.02 * k, 0}), {-0.2 * k, 0, 0}};
    add_keyframe(T, T, place_a, old_points, Rigid3{}, kPlaceA);
  }
  // Elsewhere: 0.4 m apart out along x and back, each keyframe seeing points of its own; the last
  // ones with A's appearance.
  for (int k = 0; k < kElsewhere; ++k) {
    const double x = 0.4 * (k < kElsewhere / 2 ? k + 1 : kElsewhere - k);
    const Rigid3 T_wc{so3_exp({0, 0.3, 0}), {x, 0, -1.0}};
    const Rigid3 T_cw = T_wc.inverse();
    std::vector<testing::ObservedPoint> own;
    for (const auto& p : testing::random_scene(200, rng, s.ctx->camera))
      own.push_back({T_wc * p, testing::random_descriptor(rng), octave(rng), 0});
    std::vector<MapPoint*> own_points;
    const bool look_alike = k >= kElsewhere - kLookAlikes;
    add_keyframe(T_cw, T_cw, own, own_points, Rigid3{}, look_alike ? kPlaceA : static_cast<std::uint32_t>(k + 1));
  }
  for (int k = 0; k < kCurrent; ++k) {
    const Rigid3 T{so3_exp({0.01, 0.05 + 0.01 * k, -0.02}), {-0.3 - 0.05 * k, 0.05, 0.1}};
    s.current_true.push_back(T);
    add_keyframe(T, T * kDrift.inverse(), seen_again, current_points, kDrift, kPlaceA);
  }
  testing::register_scene(s.map, *s.ctx);
  std::vector<cv::Mat> descriptors;
  for (const auto& o : place_a) descriptors.push_back(o.descriptor);
  place::TrainingParams params;
  params.branching = 10;
  params.depth = 3;
  s.vocabulary = std::make_shared<const place::Vocabulary>(place::Vocabulary::train(descriptors, params));
}

// The tiny network, except that every call from the `fail_from`-th on throws (a device error, say).
class FailingDescriptor : public vpr::GlobalDescriptor {
 public:
  explicit FailingDescriptor(int fail_from) : inner_(testing::tiny_vpr_descriptor()), fail_from_(fail_from) {}
  std::vector<float> describe(const cv::Mat& gray) override {
    if (++calls_ >= fail_from_) throw std::runtime_error("device lost (call " + std::to_string(calls_) + ")");
    return inner_->describe(gray);
  }
  int dimension() const override { return inner_->dimension(); }
  std::string name() const override { return inner_->name(); }

 private:
  std::unique_ptr<vpr::GlobalDescriptor> inner_;
  int fail_from_;
  int calls_ = 0;
};

// The sequential loop-closing rig of a scene: local mapper, tracker, relocalizer (its database
// holding every keyframe) and a loop closer with `descriptor` (and `frame_descriptor` for lost
// frames, null: none).
struct CnnLoopRig {
  CnnLoopRig(CnnLoopScene& s, std::unique_ptr<vpr::GlobalDescriptor> descriptor,
             std::unique_ptr<vpr::GlobalDescriptor> frame_descriptor = nullptr)
      : scene(s), mapper(s.map, false), tracker(s.map, sequential()), relocalizer(s.map, s.vocabulary),
        closer(s.map, mapper, tracker, relocalizer, false, false, LoopClosingParams{}, std::move(descriptor),
               std::move(frame_descriptor)) {
    for (KeyFrame* kf : s.keyframes) relocalizer.add(*kf);
  }

  // Feeds every keyframe to the closer, in id order.
  void close_loops() {
    for (KeyFrame* kf : scene.keyframes) {
      closer.insert(kf);
      closer.run_queued();
    }
    closer.flush();
  }

  static SlamConfig sequential() {
    SlamConfig config;
    config.sequential = true;
    return config;
  }

  CnnLoopScene& scene;
  LocalMapper mapper;
  Tracker tracker;
  Relocalizer relocalizer;
  LoopCloser closer;
};

struct Outcome {
  LoopClosingStats stats;
  std::vector<Rigid3> poses;
};

// The stats, and the keyframes' poses, after a rig with `descriptor` closed the scene's loops.
Outcome close_loops(CnnLoopScene& s, std::unique_ptr<vpr::GlobalDescriptor> descriptor = testing::tiny_vpr_descriptor()) {
  Outcome out;
  {
    CnnLoopRig rig(s, std::move(descriptor));
    EXPECT_TRUE(rig.closer.uses_images());
    rig.close_loops();
    out.stats = rig.closer.stats();
  }
  for (const KeyFrame* kf : s.keyframes) out.poses.push_back(kf->T_cw);
  return out;
}

TEST(CnnLoopClosing, TheRetrieverFindsTheOldGroupAndVerificationAcceptsTheLoop) {
  CnnLoopScene s;
  build(s, 11);
  const Outcome o = close_loops(s);
  const RetrieverStats& r = o.stats.retriever;
  ASSERT_TRUE(r.enabled);
  EXPECT_EQ(r.dimension, 12 * 18);
  EXPECT_EQ(r.described, static_cast<int>(s.keyframes.size()));
  EXPECT_EQ(r.without_descriptor, 0);
  ASSERT_EQ(o.stats.accepted, 1) << o.stats.events.size() << " verified";
  EXPECT_EQ(r.accepted, 1);
  for (const LoopEvent& e : o.stats.events) {
    if (!e.accepted) continue;
    EXPECT_TRUE(is_current(e.keyframe)) << e.keyframe;
    EXPECT_TRUE(is_old(e.loop_keyframe)) << e.loop_keyframe;
    EXPECT_GE(e.inliers, 40);
  }
  // The look-alikes of A elsewhere were verified (their queries reach the old group) and rejected.
  for (const LoopEvent& e : o.stats.events)
    if (!is_current(e.keyframe)) EXPECT_FALSE(e.accepted) << "keyframe " << e.keyframe;
  // The correction removed the drift of the current group.
  for (int k = 0; k < kCurrent; ++k) {
    const KeyFrame* kf = s.keyframes[static_cast<std::size_t>(kOld + kElsewhere + k)];
    EXPECT_LT((kf->T_cw.centre() - s.current_true[static_cast<std::size_t>(k)].centre()).norm(), 0.05) << "keyframe " << kf->id;
    EXPECT_FALSE(kf->global_descriptor.empty());
    EXPECT_TRUE(kf->place_image.empty()) << "the image is released once described";
  }
}

TEST(CnnLoopClosing, AThrowingDescriptorIsReportedAndTheRunGoesOn) {
  CnnLoopScene s;
  build(s, 11);
  constexpr int kFailFrom = 4;
  const Outcome o = close_loops(s, std::make_unique<FailingDescriptor>(kFailFrom));
  const RetrieverStats& r = o.stats.retriever;
  const int failed = static_cast<int>(s.keyframes.size()) - (kFailFrom - 1);
  EXPECT_EQ(r.descriptor_errors, failed);
  EXPECT_EQ(r.first_descriptor_error, "device lost (call 4)");
  EXPECT_EQ(r.without_descriptor, failed) << "a failed keyframe has no descriptor";
  EXPECT_EQ(o.stats.accepted, 0) << "no keyframe after the failure is a query";
  for (std::size_t k = kFailFrom - 1; k < s.keyframes.size(); ++k)
    EXPECT_TRUE(s.keyframes[k]->global_descriptor.empty()) << "keyframe " << k;
}

TEST(CnnLoopClosing, TheLastDeltaKeyframesAreNeverCandidatesAndTheGateJudgesByEarlierScores) {
  CnnLoopScene s;
  build(s, 12);
  const Outcome o = close_loops(s);
  const std::vector<RetrieverQuery>& queries = o.stats.retriever.queries;
  ASSERT_EQ(queries.size(), s.keyframes.size());
  place::AdaptiveGate gate;
  bool adaptive_seen = false;
  for (std::size_t i = 0; i < queries.size(); ++i) {
    const RetrieverQuery& q = queries[i];
    EXPECT_EQ(q.keyframe, i);  // every keyframe queried, in order
    EXPECT_EQ(q.scored, i > kDelta ? i - kDelta : 0);
    EXPECT_EQ(q.threshold, gate.threshold()) << "query " << i;
    adaptive_seen = adaptive_seen || gate.count() >= 10;
    EXPECT_LE(q.survivors.size(), 5u);
    for (std::size_t k = 0; k < q.survivors.size(); ++k) {
      EXPECT_LT(q.survivors[k].id + kDelta, q.keyframe) << "a keyframe of the last " << kDelta << " is a candidate";
      EXPECT_GE(q.survivors[k].score, q.threshold);
      if (k > 0) EXPECT_GE(q.survivors[k - 1].score, q.survivors[k].score);
    }
    if (is_current(q.keyframe)) {
      // The look-alikes just before the current group look like A as much as the old group does,
      // but they are among the last delta: the survivors are the old group alone.
      for (const place::RetrievalMatch& m : q.survivors) EXPECT_TRUE(is_old(m.id)) << "survivor " << m.id;
      EXPECT_FALSE(q.survivors.empty()) << "keyframe " << q.keyframe;
    }
    // The gate's distribution: every score of every query, against all but the last delta.
    const std::vector<float>& d = s.keyframes[i]->global_descriptor;
    for (std::size_t k = 0; k < q.scored; ++k) {
      const std::vector<float>& stored = s.keyframes[k]->global_descriptor;
      double dot = 0.0;
      for (std::size_t e = 0; e < d.size(); ++e) dot += static_cast<double>(stored[e]) * d[e];
      gate.record(dot);
    }
  }
  EXPECT_TRUE(adaptive_seen) << "the scene must reach the gate's 10 scores";
}

// The gate replaces BoW's temporal consistency check: every query's survivors are verified at
// once, without waiting for candidates in consecutive queries (none here is covisible with its
// query: each place has points of its own).
TEST(CnnLoopClosing, EverySurvivorGoesStraightToVerification) {
  CnnLoopScene s;
  build(s, 15);
  const Outcome o = close_loops(s);
  ASSERT_EQ(o.stats.accepted, 1);
  std::uint64_t loop_keyframe = 0;
  for (const LoopEvent& e : o.stats.events)
    if (e.accepted) loop_keyframe = e.keyframe;
  int queries_with_survivors = 0;
  for (const RetrieverQuery& q : o.stats.retriever.queries) {
    if (q.keyframe > loop_keyframe) break;  // within keyframes_between of the loop: not looked for
    int verified = 0;
    for (const LoopEvent& e : o.stats.events) verified += e.keyframe == q.keyframe ? 1 : 0;
    if (q.keyframe == loop_keyframe) {
      EXPECT_GE(verified, 1);  // verification stops at the accepted survivor
    } else {
      EXPECT_EQ(verified, static_cast<int>(q.survivors.size())) << "keyframe " << q.keyframe;
    }
    queries_with_survivors += q.survivors.empty() ? 0 : 1;
  }
  EXPECT_GE(queries_with_survivors, 2) << "the look-alikes and the current group must reach the gate";
  // The first keyframe back at A closes the loop: no run of consecutive queries is needed.
  EXPECT_EQ(loop_keyframe, static_cast<std::uint64_t>(kOld + kElsewhere));
}

// Relocalization asks the retriever with a lost frame's image: the recent keyframes count too.
TEST(CnnLoopClosing, RelocalizationCandidatesIncludeTheLastDeltaKeyframes) {
  CnnLoopScene s;
  build(s, 14);
  CnnLoopRig rig(s, testing::tiny_vpr_descriptor(), testing::tiny_vpr_descriptor());
  LoopCloser& closer = rig.closer;
  std::mt19937 noise(5);
  const cv::Mat place_a = testing::blocks_image(1000, noise);
  EXPECT_TRUE(closer.describe_lost_frame(place_a).empty()) << "no keyframe described yet";
  rig.close_loops();
  Frame lost;
  lost.place_descriptor = closer.describe_lost_frame(place_a);
  ASSERT_EQ(lost.place_descriptor.size(), static_cast<std::size_t>(12 * 18));
  std::vector<place::KeyframeId> ids;
  {
    std::lock_guard<std::mutex> lock(s.map.mutex());
    ids = closer.relocalization_candidates(lost);
  }
  ASSERT_EQ(ids.size(), 5u);
  bool recent = false;
  for (const place::KeyframeId id : ids) {
    EXPECT_TRUE(is_old(id) || id >= kOld + kElsewhere - kLookAlikes) << "keyframe " << id << " does not look like A";
    recent = recent || id + kDelta >= s.keyframes.size();
  }
  EXPECT_TRUE(recent);
  const LoopClosingStats stats = closer.stats();
  EXPECT_EQ(stats.retriever.relocalization_queries, 1);
  EXPECT_EQ(stats.retriever.relocalization_candidates, 5);
}

TEST(CnnLoopClosing, IsDeterministic) {
  CnnLoopScene a, b;
  build(a, 13);
  build(b, 13);
  const Outcome oa = close_loops(a), ob = close_loops(b);
  ASSERT_EQ(oa.stats.retriever.queries.size(), ob.stats.retriever.queries.size());
  for (std::size_t i = 0; i < oa.stats.retriever.queries.size(); ++i) {
    const RetrieverQuery& qa = oa.stats.retriever.queries[i];
    const RetrieverQuery& qb = ob.stats.retriever.queries[i];
    EXPECT_EQ(qa.threshold, qb.threshold);
    EXPECT_EQ(qa.best_score, qb.best_score);
    ASSERT_EQ(qa.survivors.size(), qb.survivors.size());
    for (std::size_t k = 0; k < qa.survivors.size(); ++k) {
      EXPECT_EQ(qa.survivors[k].id, qb.survivors[k].id);
      EXPECT_EQ(qa.survivors[k].score, qb.survivors[k].score);
    }
  }
  EXPECT_EQ(oa.stats.accepted, ob.stats.accepted);
  ASSERT_EQ(oa.poses.size(), ob.poses.size());
  for (std::size_t i = 0; i < oa.poses.size(); ++i) {
    EXPECT_EQ(oa.poses[i].t, ob.poses[i].t) << "keyframe " << i;
    EXPECT_EQ(oa.poses[i].R, ob.poses[i].R) << "keyframe " << i;
  }
}

// The stale paths of the loop closer, forced through its seams: the map's epoch moves (as another
// thread's loop correction, global BA or IMU alignment would) between a solve on a copy and the
// check of its result. Only the epoch moves, so the work redone on the map as it is must end as
// the run where nothing moved: the same loop, bit for bit the same poses and points.
int g_hook_calls = 0;
int g_bump_at_call = 0;  // 0: bump at every call
void bump_epoch(Map& map) {
  ++g_hook_calls;
  if (g_bump_at_call != 0 && g_hook_calls != g_bump_at_call) return;
  std::lock_guard<std::mutex> lock(map.mutex());
  map.bump_epoch();
}

// Sets a seam for the scope of a test.
struct Seam {
  Seam(detail::seams::MapHook& hook, int bump_at_call) : hook_(hook) {
    g_hook_calls = 0;
    g_bump_at_call = bump_at_call;
    hook_ = bump_epoch;
  }
  ~Seam() { hook_ = nullptr; }
  Seam(const Seam&) = delete;
  Seam& operator=(const Seam&) = delete;

 private:
  detail::seams::MapHook& hook_;
};

struct ClosedRun {
  Outcome outcome;
  std::vector<Eigen::Vector3d> points;  // every active point's position, by id
};

ClosedRun run_closer(unsigned seed) {
  CnnLoopScene s;
  build(s, seed);
  ClosedRun r;
  r.outcome = close_loops(s);
  for (const MapPoint* p : s.map.points()) r.points.push_back(p->position);
  return r;
}

void expect_same_map(const ClosedRun& a, const ClosedRun& b) {
  ASSERT_EQ(a.outcome.poses.size(), b.outcome.poses.size());
  for (std::size_t i = 0; i < a.outcome.poses.size(); ++i) {
    EXPECT_EQ(a.outcome.poses[i].t, b.outcome.poses[i].t) << "keyframe " << i;
    EXPECT_EQ(a.outcome.poses[i].R, b.outcome.poses[i].R) << "keyframe " << i;
  }
  ASSERT_EQ(a.points.size(), b.points.size());
  for (std::size_t i = 0; i < a.points.size(); ++i) EXPECT_EQ(a.points[i], b.points[i]) << "point " << i;
}

// The index, among the run's verifications, of the accepted one.
int accepted_verification(const LoopClosingStats& stats) {
  for (std::size_t i = 0; i < stats.events.size(); ++i)
    if (stats.events[i].accepted) return static_cast<int>(i);
  return -1;
}

TEST(LoopCloserRedo, AStaleVerificationOfTheLoopIsRedoneAndClosesItAsBefore) {
  const ClosedRun reference = run_closer(11);
  const int accepted = accepted_verification(reference.outcome.stats);
  ASSERT_GE(accepted, 0);
  EXPECT_EQ(reference.outcome.stats.verifications_redone, 0);
  // The epoch moves while the loop's own verification runs (the hook's call accepted + 1).
  ClosedRun stale;
  {
    Seam seam(detail::seams::after_loop_verification, accepted + 1);
    stale = run_closer(11);
    EXPECT_EQ(g_hook_calls, accepted + 2) << "verified once more on a new copy";
  }
  const LoopClosingStats& st = stale.outcome.stats;
  EXPECT_EQ(st.verifications_redone, 1);
  EXPECT_EQ(st.accepted, 1);
  ASSERT_EQ(st.events.size(), reference.outcome.stats.events.size());
  EXPECT_EQ(st.events[static_cast<std::size_t>(accepted)].inliers,
            reference.outcome.stats.events[static_cast<std::size_t>(accepted)].inliers);
  expect_same_map(stale, reference);
}

TEST(LoopCloserRedo, AVerificationStaleEveryTimeIsDroppedAfterThreeTries) {
  Seam seam(detail::seams::after_loop_verification, 0);
  const ClosedRun stale = run_closer(11);
  const LoopClosingStats& st = stale.outcome.stats;
  ASSERT_FALSE(st.events.empty());
  EXPECT_EQ(st.accepted, 0);
  EXPECT_EQ(st.verifications_redone, 2 * static_cast<int>(st.events.size()));
  EXPECT_EQ(g_hook_calls, 3 * static_cast<int>(st.events.size()));
  EXPECT_EQ(st.essential_graphs_redone, 0);
}

TEST(LoopCloserRedo, AStaleEssentialGraphIsSolvedAgainUnderTheLockAsTheLockedSolve) {
  const ClosedRun reference = run_closer(11);
  ASSERT_EQ(reference.outcome.stats.accepted, 1);
  EXPECT_EQ(reference.outcome.stats.essential_graphs_redone, 0);
  ClosedRun stale;
  {
    Seam seam(detail::seams::after_essential_graph_solve, 1);
    stale = run_closer(11);
    EXPECT_EQ(g_hook_calls, 1);
  }
  EXPECT_EQ(stale.outcome.stats.essential_graphs_redone, 1);
  EXPECT_EQ(stale.outcome.stats.accepted, 1);
  EXPECT_EQ(stale.outcome.stats.global_ba_applied, reference.outcome.stats.global_ba_applied);
  // The off-lock solve equals the locked one bit for bit (EssentialGraph.SolvedOnACopyEquals...),
  // so the redone solve must leave the map exactly as the reference's applied copy did.
  expect_same_map(stale, reference);
}

}  // namespace
}  // namespace orbgpu::slam
