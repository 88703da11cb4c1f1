#include <algorithm>
#include <random>
#include <stdexcept>

#include <gtest/gtest.h>

#include "essential_graph.hpp"
#include "pose_graph_terms.hpp"
#include "pose_graph_test_support.hpp"

namespace orbgpu::slam {
namespace {

using testing::Ring;

struct Errors {
  double centre = 0, rotation_deg = 0;  // the largest over the ring
};

Errors errors(const Ring& r) {
  Errors e;
  for (std::size_t k = 0; k < r.kfs.size(); ++k) {
    e.centre = std::max(e.centre, (r.kfs[k]->T_cw.centre() - r.truth[k].centre()).norm());
    e.rotation_deg = std::max(e.rotation_deg, testing::rotation_error_deg(r.kfs[k]->T_cw, r.truth[k]));
  }
  return e;
}

Errors drift_errors(const Ring& r) {
  Errors e;
  for (std::size_t k = 0; k < r.kfs.size(); ++k) {
    e.centre = std::max(e.centre, (r.drifted[k].centre() - r.truth[k].centre()).norm());
    e.rotation_deg = std::max(e.rotation_deg, testing::rotation_error_deg(r.drifted[k], r.truth[k]));
  }
  return e;
}

TEST(EssentialGraph, RemovesAnInjectedDrift6Dof) {
  Ring r;
  testing::build_ring(r, 40, {0.0005, 0.004, -0.0005}, {0.002, -0.004, 0.002});
  const Errors drift = drift_errors(r);
  ASSERT_GT(drift.centre, 0.5);
  ASSERT_GT(drift.rotation_deg, 5.0);
  const Rigid3 loop_before = r.input.loop_kf->T_cw, root_before = r.kfs[0]->T_cw;

  const auto result = detail::optimize_essential_graph(r.map, r.input);
  EXPECT_EQ(result.keyframes, 40);
  EXPECT_GT(result.iterations, 0);
  // Least squares spreads what is left of the drift along the ring: about a tenth.
  const Errors after = errors(r);
  EXPECT_LT(after.centre, 0.15 * drift.centre);
  EXPECT_LT(after.rotation_deg, 0.15 * drift.rotation_deg);
  // The loop keyframe and the root stay where they were.
  EXPECT_EQ(r.input.loop_kf->T_cw.R, loop_before.R);
  EXPECT_EQ(r.input.loop_kf->T_cw.t, loop_before.t);
  EXPECT_EQ(r.kfs[0]->T_cw.t, root_before.t);
}

TEST(EssentialGraph, RemovesYawAndTranslationDriftIn4DofKeepingRollAndPitch) {
  Ring r;
  testing::build_ring(r, 40, {0, 0.004, 0}, {0.002, -0.004, 0.002});  // camera y: the world's vertical
  r.input.four_dof = true;
  const Errors drift = drift_errors(r);
  ASSERT_GT(drift.centre, 0.5);
  ASSERT_GT(drift.rotation_deg, 5.0);
  std::vector<Eigen::Vector3d> up_before;  // the world's z seen from each camera
  for (KeyFrame* kf : r.kfs) up_before.push_back(kf->T_cw.R.col(2));

  detail::optimize_essential_graph(r.map, r.input);
  const Errors after = errors(r);
  EXPECT_LT(after.centre, 0.15 * drift.centre);
  EXPECT_LT(after.rotation_deg, 0.15 * drift.rotation_deg);
  for (std::size_t k = 0; k < r.kfs.size(); ++k)
    EXPECT_LT((r.kfs[k]->T_cw.R.col(2) - up_before[k]).norm(), 1e-9) << "keyframe " << k;
}

TEST(EssentialGraph, MovesPointsWithTheirReferenceKeyframe) {
  Ring r;
  testing::build_ring(r, 30, {0.002, -0.0015, 0.004}, {0.01, -0.008, 0.006});
  std::mt19937 rng(3);
  const Eigen::Vector3d in_camera(0.3, -0.2, 4.0);
  // One point of the corrected group (it already moved with the correction) and one outside it.
  KeyFrame* grouped = r.input.current_kf;
  KeyFrame* outside = r.kfs[15];
  MapPoint* a = r.map.create_point(grouped->T_cw.inverse() * in_camera, grouped, testing::random_descriptor(rng));
  MapPoint* b = r.map.create_point(outside->T_cw.inverse() * in_camera, outside, testing::random_descriptor(rng));
  r.map.add(a);
  r.map.add(b);
  detail::optimize_essential_graph(r.map, r.input);
  EXPECT_LT((grouped->T_cw * a->position - in_camera).norm(), 1e-9);
  EXPECT_LT((outside->T_cw * b->position - in_camera).norm(), 1e-9);
  EXPECT_GT((b->position - r.drifted[15].inverse() * in_camera).norm(), 0.01);  // it did move
}

TEST(EssentialGraph, RotatesVelocitiesWithTheirKeyframe) {
  Ring r;
  testing::build_ring(r, 30, {0, 0.004, 0}, {0.01, -0.008, 0.006});
  r.input.four_dof = true;
  KeyFrame* kf = r.kfs[20];
  const Eigen::Vector3d v_camera(0.5, 0.1, 1.0);  // the velocity seen from the camera
  kf->has_nav = true;
  kf->nav.v_wb = kf->T_cw.R.transpose() * v_camera;
  const Rigid3 T_cb{so3_exp({0.01, 0.02, -0.01}), {0.05, 0.01, 0.0}};
  const Rigid3 T_wb = kf->T_cw.inverse() * T_cb;
  kf->nav.R_wb = T_wb.R;
  kf->nav.p_wb = T_wb.t;
  detail::optimize_essential_graph(r.map, r.input);
  EXPECT_LT((kf->T_cw.R * kf->nav.v_wb - v_camera).norm(), 1e-9);
  const Rigid3 T_cb_after = kf->T_cw * Rigid3{kf->nav.R_wb, kf->nav.p_wb};
  EXPECT_LT((T_cb_after.R - T_cb.R).norm(), 1e-9);
  EXPECT_LT((T_cb_after.t - T_cb.t).norm(), 1e-9);
}

// The analytic Jacobians of the factor against automatic differentiation of the functors, away
// from the origin (non-zero updates, as in the solver's later iterations).
void compare_factor(bool four_dof, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0, 1);
  const auto random_pose = [&](double angle) {
    return Rigid3{so3_exp({angle * n(rng), angle * n(rng), angle * n(rng)}), {n(rng), n(rng), n(rng)}};
  };
  const Rigid3 Ti0 = random_pose(1.0), Tj0 = random_pose(1.0);
  const Rigid3 T_ij = random_pose(0.05) * Ti0 * Tj0.inverse();
  const int size = four_dof ? 4 : 6;
  std::vector<double> ui(static_cast<std::size_t>(size)), uj(static_cast<std::size_t>(size));
  for (auto* u : {&ui, &uj})
    for (double& x : *u) x = 0.1 * n(rng);
  std::unique_ptr<ceres::CostFunction> reference(four_dof ? detail::RelativePose4DofCost::create(Ti0, Tj0, T_ij)
                                                          : detail::RelativePoseCost::create(Ti0, Tj0, T_ij));
  const detail::RelativePoseFactor factor(Ti0, Tj0, T_ij, four_dof);
  const double* params[2] = {ui.data(), uj.data()};
  double r_ref[6], r[6];
  std::vector<double> Ji_ref(6 * size), Jj_ref(6 * size), Ji(6 * size), Jj(6 * size);
  double* J_ref[2] = {Ji_ref.data(), Jj_ref.data()};
  double* J[2] = {Ji.data(), Jj.data()};
  ASSERT_TRUE(reference->Evaluate(params, r_ref, J_ref));
  ASSERT_TRUE(factor.Evaluate(params, r, J));
  for (int k = 0; k < 6; ++k) EXPECT_NEAR(r[k], r_ref[k], 1e-12) << "residual " << k;
  double largest = 0;
  for (std::size_t k = 0; k < Ji.size(); ++k) {
    EXPECT_NEAR(Ji[k], Ji_ref[k], 1e-9) << "d/du_i " << k;
    EXPECT_NEAR(Jj[k], Jj_ref[k], 1e-9) << "d/du_j " << k;
    largest = std::max({largest, std::abs(Ji_ref[k]), std::abs(Jj_ref[k])});
  }
  EXPECT_GT(largest, 0.1);
}

TEST(EssentialGraph, AnalyticJacobiansMatchAutomaticDifferentiation) {
  for (unsigned seed = 1; seed <= 5; ++seed) {
    compare_factor(false, seed);
    compare_factor(true, seed);
  }
}

// Six keyframes in a chain (the spanning tree), a loop edge 3-0 from an earlier loop, and this
// loop closing 5 with 1.
struct SmallGraph {
  Map map;
  std::vector<KeyFrame*> kfs;
  detail::EssentialGraphInput input;
};

void link(KeyFrame* a, KeyFrame* b, int weight) {
  a->add_connection(b, weight);
  b->add_connection(a, weight);
}

void build_small(SmallGraph& g) {
  const auto ctx = testing::make_context();
  const auto features = std::make_shared<FrameFeatures>();
  features->grid = FeatureGrid(features->keys, ctx->camera.width, ctx->camera.height);
  for (int k = 0; k < 7; ++k) {
    Frame f(static_cast<std::uint64_t>(k), k, ctx, features);
    f.T_cw = Rigid3{so3_exp({0, 0.05 * k, 0}), {-0.4 * k, 0, 0.01 * k * k}};
    KeyFrame* kf = g.map.create_keyframe(f);
    kf->is_root = k == 0;
    if (k > 0 && k < 6) {
      // The spanning tree is the chain but for keyframe 4, a child of 2; the inertial chain is 0..5.
      kf->parent = k == 4 ? g.kfs[2] : g.kfs.back();
      kf->parent->children.insert(kf);
      kf->previous = g.kfs.back();
      g.kfs.back()->next = kf;
      link(kf, g.kfs.back(), 200);
    }
    g.map.add(kf);
    g.kfs.push_back(kf);
  }
  const auto& K = g.kfs;
  link(K[2], K[0], 120);  // covisibility edge
  link(K[3], K[1], 99);   // too weak
  link(K[4], K[2], 100);  // just strong enough
  link(K[3], K[0], 130);  // a loop edge already
  link(K[5], K[0], 150);  // a new connection already
  link(K[4], K[0], 30);   // a new connection too weak
  K[3]->loop_edges.insert(K[0]);
  K[0]->loop_edges.insert(K[3]);
  K[5]->loop_edges.insert(K[1]);  // this loop, recorded by the loop closer before the graph runs
  K[1]->loop_edges.insert(K[5]);
  K[6]->bad = true;  // culled, not yet purged: no edges
  K[6]->parent = K[2];
  link(K[6], K[2], 300);
  g.input.loop_kf = K[1];
  g.input.current_kf = K[5];
  g.input.non_corrected[K[5]] = K[5]->T_cw;
  g.input.corrected[K[5]] = Rigid3{so3_exp({0.01, 0, 0}), {0.1, 0.0, 0.0}} * K[5]->T_cw;
  g.input.new_connections[K[5]] = {K[1], K[0]};
  g.input.new_connections[K[4]] = {K[0]};
}

TEST(EssentialGraph, BuildsTheEdgesOfOrbSlam) {
  SmallGraph g;
  build_small(g);
  const auto edges = detail::essential_graph_edges(g.map, g.input);
  std::vector<std::pair<std::uint64_t, std::uint64_t>> pairs;
  for (const auto& e : edges) pairs.emplace_back(e.i->id, e.j->id);
  const std::vector<std::pair<std::uint64_t, std::uint64_t>> expected{
      {5, 0}, {5, 1},  // new connections (5-1 closes the loop whatever its weight)
      {1, 0}, {2, 1}, {2, 0},  // tree, covisibility 120
      {3, 2}, {3, 0},          // tree, loop edge (not again as covisibility)
      {4, 2}, {4, 3},          // tree, covisibility 200 (3 is not 4's parent)
      {5, 4}};                 // tree
  EXPECT_EQ(pairs, expected);
  const auto& K = g.kfs;
  // New connections are measured between corrected poses, the others between non-corrected ones.
  const Rigid3 loop_edge = g.input.corrected.at(K[5]) * K[1]->T_cw.inverse();
  EXPECT_LT((edges[1].T_ij.t - loop_edge.t).norm(), 1e-12);
  const Rigid3 tree_edge = g.input.non_corrected.at(K[5]) * K[4]->T_cw.inverse();
  EXPECT_LT((edges.back().T_ij.t - tree_edge.t).norm(), 1e-12);

  const auto result = detail::optimize_essential_graph(g.map, g.input);
  EXPECT_EQ(result.edges, 10);
  EXPECT_EQ(result.keyframes, 6);
}

TEST(EssentialGraph, FourDofFollowsTheInertialChain) {
  SmallGraph g;
  build_small(g);
  g.input.four_dof = true;
  std::vector<std::pair<std::uint64_t, std::uint64_t>> pairs;
  for (const auto& e : detail::essential_graph_edges(g.map, g.input)) pairs.emplace_back(e.i->id, e.j->id);
  const std::vector<std::pair<std::uint64_t, std::uint64_t>> expected{
      {5, 0}, {5, 1}, {1, 0}, {2, 1}, {2, 0}, {3, 2}, {3, 0},
      {4, 3}, {4, 2},  // the previous keyframe, then covisibility 100 with the tree parent
      {5, 4}};
  EXPECT_EQ(pairs, expected);
}

TEST(EssentialGraph, RejectsAMissingLoop) {
  SmallGraph g;
  build_small(g);
  const std::uint64_t epoch = g.map.epoch();
  g.input.loop_kf = nullptr;
  EXPECT_THROW(detail::optimize_essential_graph(g.map, g.input), std::invalid_argument);
  g.input.loop_kf = g.input.current_kf;
  EXPECT_THROW(detail::optimize_essential_graph(g.map, g.input), std::invalid_argument);
  g.input.loop_kf = g.kfs[1];
  g.input.min_covisibility_weight = -1;
  EXPECT_THROW(detail::essential_graph_edges(g.map, g.input), std::invalid_argument);
  EXPECT_EQ(g.map.epoch(), epoch);
}

// A point seen from `kf` at `in_camera`, in the map.
MapPoint* point_of(Map& map, KeyFrame* kf, const Eigen::Vector3d& in_camera, std::mt19937& rng) {
  MapPoint* p = map.create_point(kf->T_cw.inverse() * in_camera, kf, testing::random_descriptor(rng));
  map.add(p);
  return p;
}

TEST(EssentialGraph, SolvedOnACopyEqualsSolvedOnTheMapBitForBit) {
  Ring a, b;
  testing::build_ring(a, 30, {0.002, -0.0015, 0.004}, {0.01, -0.008, 0.006});
  testing::build_ring(b, 30, {0.002, -0.0015, 0.004}, {0.01, -0.008, 0.006});
  std::mt19937 rng_a(5), rng_b(5);
  std::vector<MapPoint*> pa, pb;
  for (std::size_t k = 0; k < a.kfs.size(); k += 4) {
    pa.push_back(point_of(a.map, a.kfs[k], {0.3, -0.2, 4.0 + 0.1 * static_cast<double>(k)}, rng_a));
    pb.push_back(point_of(b.map, b.kfs[k], {0.3, -0.2, 4.0 + 0.1 * static_cast<double>(k)}, rng_b));
  }
  detail::optimize_essential_graph(a.map, a.input);

  // b: gathered, then the map's poses and links scrambled while the copy is solved (the solve
  // must read only the copy), restored before the apply.
  const detail::EssentialGraphSnapshot snapshot = detail::gather_essential_graph(b.map, b.input);
  std::vector<Rigid3> saved;
  for (KeyFrame* kf : b.kfs) {
    saved.push_back(kf->T_cw);
    kf->T_cw = Rigid3{};
  }
  b.kfs[10]->add_connection(b.kfs[20], 500);
  const detail::EssentialGraphSolution solution = detail::solve_essential_graph(snapshot);
  for (std::size_t k = 0; k < b.kfs.size(); ++k) b.kfs[k]->T_cw = saved[k];
  ASSERT_TRUE(detail::apply_essential_graph(b.map, snapshot, solution));
  for (std::size_t k = 0; k < a.kfs.size(); ++k) {
    EXPECT_EQ(a.kfs[k]->T_cw.R, b.kfs[k]->T_cw.R) << "keyframe " << k;
    EXPECT_EQ(a.kfs[k]->T_cw.t, b.kfs[k]->T_cw.t) << "keyframe " << k;
  }
  for (std::size_t i = 0; i < pa.size(); ++i) EXPECT_EQ(pa[i]->position, pb[i]->position) << "point " << i;
  EXPECT_EQ(a.map.epoch(), b.map.epoch());
  EXPECT_GT((a.kfs[15]->T_cw.t - a.drifted[15].t).norm(), 0.01);  // it did move
}

TEST(EssentialGraph, AStaleApplyWritesNothing) {
  Ring r;
  testing::build_ring(r, 30, {0.002, -0.0015, 0.004}, {0.01, -0.008, 0.006});
  std::mt19937 rng(7);
  MapPoint* p = point_of(r.map, r.kfs[15], {0.3, -0.2, 4.0}, rng);
  const detail::EssentialGraphSnapshot snapshot = detail::gather_essential_graph(r.map, r.input);
  const detail::EssentialGraphSolution solution = detail::solve_essential_graph(snapshot);
  std::vector<Rigid3> before;
  for (KeyFrame* kf : r.kfs) before.push_back(kf->T_cw);
  const Eigen::Vector3d point_before = p->position;
  r.map.bump_epoch();  // the map moved as a whole during the solve
  const std::uint64_t epoch = r.map.epoch();
  EXPECT_FALSE(detail::apply_essential_graph(r.map, snapshot, solution));
  for (std::size_t k = 0; k < r.kfs.size(); ++k) {
    EXPECT_EQ(r.kfs[k]->T_cw.R, before[k].R);
    EXPECT_EQ(r.kfs[k]->T_cw.t, before[k].t);
  }
  EXPECT_EQ(p->position, point_before);
  EXPECT_EQ(r.map.epoch(), epoch);
  // A solution of another snapshot is refused.
  detail::EssentialGraphSolution wrong = solution;
  wrong.poses.pop_back();
  EXPECT_THROW(detail::apply_essential_graph(r.map, snapshot, wrong), std::invalid_argument);
}

TEST(EssentialGraph, KeyframesMadeDuringTheSolveMoveWithTheirParentOrTheNearestOlder) {
  Ring r;
  testing::build_ring(r, 30, {0.002, -0.0015, 0.004}, {0.01, -0.008, 0.006});
  std::mt19937 rng(9);
  const detail::EssentialGraphSnapshot snapshot = detail::gather_essential_graph(r.map, r.input);
  const detail::EssentialGraphSolution solution = detail::solve_essential_graph(snapshot);
  // Meanwhile: one keyframe local mapping connected (a parent in the graph, not the newest) and
  // one tracking just made (no parent yet), each with a point of its own.
  KeyFrame* current = r.input.current_kf;
  KeyFrame* parent = r.kfs[20];
  const Rigid3 step{so3_exp({0.0, 0.05, 0.0}), {0.1, 0.0, 0.2}};
  const auto make = [&](const Rigid3& T_cw) {
    Frame f(r.map.all_keyframes().size(), 0, current->ctx, current->features);
    f.T_cw = T_cw;
    return r.map.create_keyframe(f);
  };
  KeyFrame* connected = make(step * parent->T_cw);
  connected->parent = parent;
  parent->children.insert(connected);
  r.map.add(connected);
  KeyFrame* tracked = make(step * connected->T_cw);
  const Eigen::Vector3d in_camera(0.3, -0.2, 4.0);
  MapPoint* p = point_of(r.map, tracked, in_camera, rng);
  const Rigid3 connected_from_parent = connected->T_cw * parent->T_cw.inverse();
  const Rigid3 tracked_from_connected = tracked->T_cw * connected->T_cw.inverse();

  ASSERT_TRUE(detail::apply_essential_graph(r.map, snapshot, solution));
  EXPECT_GT((parent->T_cw.t - snapshot.origin[20].t).norm(), 0.01);  // the parent did move
  const Rigid3 a = connected->T_cw * parent->T_cw.inverse();
  EXPECT_LT((a.R - connected_from_parent.R).norm(), 1e-9);
  EXPECT_LT((a.t - connected_from_parent.t).norm(), 1e-9);
  const Rigid3 b = tracked->T_cw * connected->T_cw.inverse();
  EXPECT_LT((b.R - tracked_from_connected.R).norm(), 1e-9);
  EXPECT_LT((b.t - tracked_from_connected.t).norm(), 1e-9);
  EXPECT_LT((tracked->T_cw * p->position - in_camera).norm(), 1e-9);
}

TEST(EssentialGraph, IsDeterministic) {
  Ring a, b;
  testing::build_ring(a, 25, {0.002, -0.0015, 0.004}, {0.01, -0.008, 0.006});
  testing::build_ring(b, 25, {0.002, -0.0015, 0.004}, {0.01, -0.008, 0.006});
  detail::optimize_essential_graph(a.map, a.input);
  detail::optimize_essential_graph(b.map, b.input);
  for (std::size_t k = 0; k < a.kfs.size(); ++k) {
    EXPECT_EQ(a.kfs[k]->T_cw.R, b.kfs[k]->T_cw.R);
    EXPECT_EQ(a.kfs[k]->T_cw.t, b.kfs[k]->T_cw.t);
  }
}

}  // namespace
}  // namespace orbgpu::slam
