#pragma once
// Essential-graph optimization of a loop correction (private to src/slam; ORB-SLAM's
// OptimizeEssentialGraph written from its published description): every active keyframe pose is
// optimized over a sparse graph of relative-pose edges, then each map point moves with its
// reference keyframe.
#include <cstddef>
#include <cstdint>
#include <map>
#include <set>
#include <vector>

#include "orbgpu/slam/keyframe.hpp"
#include "orbgpu/slam/map.hpp"
#include "orbgpu/slam/ordering.hpp"
#include "orbgpu/slam/rigid.hpp"

namespace orbgpu::slam::detail {

struct EssentialGraphInput {
  KeyFrame* loop_kf = nullptr;  // the matched old keyframe (kept fixed)
  KeyFrame* current_kf = nullptr;
  // T_cw of the current keyframe's covisible group before and after the loop correction.
  std::map<KeyFrame*, Rigid3, ById<KeyFrame>> non_corrected, corrected;
  // The new links the correction created (ORB-SLAM's LoopConnections).
  std::map<KeyFrame*, std::set<KeyFrame*, ById<KeyFrame>>, ById<KeyFrame>> new_connections;
  bool four_dof = false;  // stereo-inertial after IMU init: yaw + translation only
  int min_covisibility_weight = 100;
};

struct EssentialGraphResult {
  int keyframes = 0, edges = 0, iterations = 0;
  double ms = 0;
};

// One edge of the graph, i < j by id: the measured T_ij = T_i * T_j^-1.
struct EssentialEdge {
  KeyFrame* i;
  KeyFrame* j;
  Rigid3 T_ij;
};

// The edges in a fixed order: first the new connections of weight >= min_covisibility_weight
// (the current-loop pair whatever its weight), measured between the corrected poses (else the
// pose now) as they carry the loop; then for each active keyframe by id its spanning-tree parent,
// its loop edges to older keyframes (but this loop's current-loop pair, which the loop closer may
// have recorded before the call, and pairs among the new connections) and its older covisible keyframes of weight >=
// min_covisibility_weight (neither parent, child, loop edge nor new connection), measured between
// the non-corrected poses (else the pose now). 4-DoF (ORB-SLAM3's inertial essential graph): the
// previous keyframe of the inertial chain takes the parent's place (the parent where a keyframe
// has no previous one), and covisibility skips the previous and next keyframes instead of the
// parent and children (the previous keyframe's edge is kept). Throws std::invalid_argument
// without loop_kf or current_kf, where they are the same, or for a negative minimum weight.
std::vector<EssentialEdge> essential_graph_edges(const Map& map, const EssentialGraphInput& input);

// The copied state of an essential-graph optimization, taken under the map mutex, so the solve
// runs without it (as the global BA): the nodes, their starting poses and the edges between them.
struct EssentialGraphSnapshot {
  std::uint64_t epoch = 0;  // Map::epoch() at gather
  bool four_dof = false;
  std::vector<KeyFrame*> keyframes;  // the active keyframes, by id
  std::vector<Rigid3> origin;        // parallel: the starting pose (`corrected` where present, else the pose then)
  std::vector<char> fixed;           // parallel: the loop keyframe and the map's root
  struct Edge {
    int i, j;  // into keyframes
    Rigid3 T_ij;
  };
  std::vector<Edge> edges;  // in essential_graph_edges' order
  // Map::all_keyframes().size() at gather: keyframes from this id on were made during the solve.
  std::size_t keyframes_made = 0;
};

struct EssentialGraphSolution {
  std::vector<Rigid3> poses;  // parallel to snapshot.keyframes
  int iterations = 0;
  double ms = 0;
};

// Under the map mutex. Throws as essential_graph_edges.
EssentialGraphSnapshot gather_essential_graph(const Map& map, const EssentialGraphInput& input);

// Touches nothing of the map: 20 iterations, unit weights, no robust loss; fixed nodes keep their
// origin.
EssentialGraphSolution solve_essential_graph(const EssentialGraphSnapshot& snapshot);

// Under the map mutex with local mapping stopped: the solved keyframes take their poses;
// keyframes made during the solve (ids from keyframes_made on, not yet in the graph) move with
// the correction of their spanning-tree parent, else of the nearest older corrected keyframe (a
// keyframe tracking made has no parent until local mapping connects it), in id order; every map
// point then moves with its reference keyframe (from the pose the solve started from to the
// solved one); navigation states (velocity, body pose) rotate with their keyframe. False, and
// nothing written, when the map's epoch changed since gather (it moved as a whole: the solution
// is in an old world); true bumps the epoch. Throws std::invalid_argument for a solution that is
// not of the snapshot.
bool apply_essential_graph(Map& map, const EssentialGraphSnapshot& snapshot, const EssentialGraphSolution& solution);

// gather, solve and apply at once: call with the map mutex held and local mapping stopped. Every
// active keyframe pose is optimized over the essential graph (spanning tree, loop edges,
// covisibility >= min weight, new connections) and each map point moves with its reference
// keyframe; the loop keyframe and the map's root stay fixed. Bumps the map epoch. Throws as
// essential_graph_edges, before changing anything.
EssentialGraphResult optimize_essential_graph(Map& map, const EssentialGraphInput& input);

}  // namespace orbgpu::slam::detail
