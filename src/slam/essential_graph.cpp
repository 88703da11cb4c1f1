#include "essential_graph.hpp"

#include <chrono>
#include <stdexcept>
#include <string>
#include <utility>

#include "bundle_problem.hpp"
#include "pose_correction.hpp"
#include "pose_graph_terms.hpp"

namespace orbgpu::slam::detail {

namespace {

using KeyFrameSet = std::set<KeyFrame*, ById<KeyFrame>>;

Rigid3 pose_in(const std::map<KeyFrame*, Rigid3, ById<KeyFrame>>& poses, KeyFrame* kf) {
  const auto it = poses.find(kf);
  return it == poses.end() ? kf->T_cw : it->second;
}

std::pair<std::uint64_t, std::uint64_t> pair_of(const KeyFrame* a, const KeyFrame* b) {
  return a->id < b->id ? std::make_pair(a->id, b->id) : std::make_pair(b->id, a->id);
}

void check(const EssentialGraphInput& input) {
  if (input.loop_kf == nullptr || input.current_kf == nullptr)
    throw std::invalid_argument("essential graph: loop_kf and current_kf are required");
  if (input.loop_kf == input.current_kf)
    throw std::invalid_argument("essential graph: loop_kf and current_kf are the same keyframe");
  if (input.min_covisibility_weight < 0)
    throw std::invalid_argument("essential graph: min_covisibility_weight must be >= 0, got " +
                                std::to_string(input.min_covisibility_weight));
}

// The active keyframes of the graph.
KeyFrameSet graph_keyframes(const Map& map) {
  KeyFrameSet out;
  for (KeyFrame* kf : map.keyframes())
    if (!kf->bad) out.insert(kf);
  return out;
}

std::vector<EssentialEdge> edges_of(const KeyFrameSet& nodes, const EssentialGraphInput& input) {
  std::vector<EssentialEdge> edges;
  std::set<std::pair<std::uint64_t, std::uint64_t>> loop_pairs;
  // The new connections first: measured between corrected poses, they carry the loop.
  for (const auto& [kf, linked] : input.new_connections) {
    if (!nodes.count(kf)) continue;
    const Rigid3 Ti = pose_in(input.corrected, kf);
    for (KeyFrame* other : linked) {
      if (other == kf || !nodes.count(other)) continue;
      const bool closing_pair = kf == input.current_kf && other == input.loop_kf;
      if (!closing_pair && kf->weight(other) < input.min_covisibility_weight) continue;
      if (!loop_pairs.insert(pair_of(kf, other)).second) continue;
      edges.push_back({kf, other, Ti * pose_in(input.corrected, other).inverse()});
    }
  }
  // Then, by keyframe, the spanning tree (4-DoF: the inertial chain), the loop edges and the
  // strong covisibility, measured between the poses before the correction.
  for (KeyFrame* kf : nodes) {
    const Rigid3 Ti = pose_in(input.non_corrected, kf);
    const auto add = [&](KeyFrame* other) { edges.push_back({kf, other, Ti * pose_in(input.non_corrected, other).inverse()}); };
    const bool chained = input.four_dof && kf->previous && nodes.count(kf->previous);
    KeyFrame* link = chained ? kf->previous : kf->parent;
    if (link && nodes.count(link)) add(link);
    // This loop's own edge (the loop closer may have recorded it already) is measured by the
    // correction, among the new connections, never between the drifted poses.
    for (KeyFrame* other : kf->loop_edges)
      if (other->id < kf->id && nodes.count(other) && !loop_pairs.count(pair_of(kf, other)) &&
          pair_of(kf, other) != pair_of(input.current_kf, input.loop_kf))
        add(other);
    for (const auto& [other, weight] : kf->connections()) {
      if (weight < input.min_covisibility_weight || other->id >= kf->id || !nodes.count(other)) continue;
      if (kf->loop_edges.count(other) || loop_pairs.count(pair_of(kf, other))) continue;
      if (input.four_dof ? other == kf->previous || other == kf->next || other == link
                         : other == kf->parent || kf->children.count(other) != 0)
        continue;
      add(other);
    }
  }
  return edges;
}


}  // namespace

std::vector<EssentialEdge> essential_graph_edges(const Map& map, const EssentialGraphInput& input) {
  check(input);
  return edges_of(graph_keyframes(map), input);
}

EssentialGraphSnapshot gather_essential_graph(const Map& map, const EssentialGraphInput& input) {
  check(input);
  const KeyFrameSet nodes = graph_keyframes(map);
  EssentialGraphSnapshot s;
  s.epoch = map.epoch();
  s.four_dof = input.four_dof;
  s.keyframes_made = map.all_keyframes().size();
  std::map<const KeyFrame*, int> slot;  // lookup only, never iterated
  for (KeyFrame* kf : nodes) {
    slot.emplace(kf, static_cast<int>(s.keyframes.size()));
    s.keyframes.push_back(kf);
    s.origin.push_back(pose_in(input.corrected, kf));
    s.fixed.push_back(kf == input.loop_kf || kf->is_root ? 1 : 0);
  }
  for (const EssentialEdge& e : edges_of(nodes, input)) s.edges.push_back({slot.at(e.i), slot.at(e.j), e.T_ij});
  return s;
}

EssentialGraphSolution solve_essential_graph(const EssentialGraphSnapshot& s) {
  const auto start = std::chrono::steady_clock::now();
  const std::size_t n = s.keyframes.size();
  if (s.origin.size() != n || s.fixed.size() != n)
    throw std::invalid_argument("essential graph: the snapshot's origins and fixed flags are not of its keyframes");
  BundleProblem problem(s.four_dof ? BundleProblem::Capacity{0, 0, 4 * n} : BundleProblem::Capacity{0, n, 0});
  std::vector<int> block(n);
  const double zero4[4] = {0, 0, 0, 0};
  for (std::size_t k = 0; k < n; ++k)
    block[k] = s.four_dof ? problem.add_block(zero4, 4, s.fixed[k] != 0) : problem.add_pose(s.origin[k], s.fixed[k] != 0);
  const auto parameters = [&](int k) {
    const int b = block[static_cast<std::size_t>(k)];
    return s.four_dof ? problem.block(b) : problem.pose_update(b);
  };
  for (const EssentialGraphSnapshot::Edge& e : s.edges) {
    const Rigid3& Ti = s.origin.at(static_cast<std::size_t>(e.i));
    const Rigid3& Tj = s.origin.at(static_cast<std::size_t>(e.j));
    problem.add_residual(new RelativePoseFactor(Ti, Tj, e.T_ij, s.four_dof), nullptr, {parameters(e.i), parameters(e.j)});
  }
  EssentialGraphSolution solution;
  if (!s.edges.empty()) {
    problem.solve(20, BundleProblem::Linear::SparseNormalCholesky);
    solution.iterations = problem.iterations();
  }
  solution.poses.reserve(n);
  for (std::size_t k = 0; k < n; ++k)
    solution.poses.push_back(s.fixed[k] ? s.origin[k]
                             : s.four_dof ? apply_4dof_update(s.origin[k], problem.block(block[k]))
                                          : problem.pose(block[k]));
  solution.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return solution;
}

bool apply_essential_graph(Map& map, const EssentialGraphSnapshot& s, const EssentialGraphSolution& solution) {
  if (solution.poses.size() != s.keyframes.size())
    throw std::invalid_argument("essential graph: the solution (" + std::to_string(solution.poses.size()) +
                                " poses) is not of the snapshot (" + std::to_string(s.keyframes.size()) + " keyframes)");
  if (map.epoch() != s.epoch) return false;
  struct Correction {
    Rigid3 before, after;  // the pose the solve started from and the solved one
  };
  std::map<KeyFrame*, Correction, ById<KeyFrame>> corrected;
  for (std::size_t k = 0; k < s.keyframes.size(); ++k) {
    KeyFrame* kf = s.keyframes[k];
    const Rigid3 stored = kf->T_cw;
    kf->T_cw = solution.poses[k];
    carry_nav(*kf, stored);
    corrected.emplace(kf, Correction{s.origin[k], solution.poses[k]});
  }
  // Keyframes made during the solve were placed against the poses it started from.
  const auto& all = map.all_keyframes();
  for (std::size_t id = s.keyframes_made; id < all.size(); ++id) {
    KeyFrame* kf = all[id].get();
    if (kf->bad) continue;
    auto anchor = kf->parent ? corrected.find(kf->parent) : corrected.end();
    if (anchor == corrected.end()) {
      anchor = corrected.lower_bound(kf);  // the first not older: step back to the nearest older
      if (anchor == corrected.begin()) continue;
      --anchor;
    }
    const Rigid3 stored = kf->T_cw;
    const Rigid3 after = stored * anchor->second.before.inverse() * anchor->second.after;
    kf->T_cw = after;
    carry_nav(*kf, stored);
    corrected.emplace(kf, Correction{stored, after});
  }
  for (MapPoint* p : map.points()) {
    if (p->bad || p->reference == nullptr) continue;
    const auto it = corrected.find(p->reference);
    if (it == corrected.end()) continue;
    p->position = it->second.after.inverse() * (it->second.before * p->position);
    p->update_normal_and_depth(p->reference->ctx->scales);
  }
  map.bump_epoch();
  return true;
}

EssentialGraphResult optimize_essential_graph(Map& map, const EssentialGraphInput& input) {
  const auto start = std::chrono::steady_clock::now();
  const EssentialGraphSnapshot snapshot = gather_essential_graph(map, input);
  const EssentialGraphSolution solution = solve_essential_graph(snapshot);
  apply_essential_graph(map, snapshot, solution);  // the epoch is the gather's: nothing ran between
  EssentialGraphResult result;
  result.keyframes = static_cast<int>(snapshot.keyframes.size());
  result.edges = static_cast<int>(snapshot.edges.size());
  result.iterations = solution.iterations;
  result.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace orbgpu::slam::detail
