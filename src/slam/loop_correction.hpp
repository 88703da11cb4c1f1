#pragma once
// The map side of a loop closure (ORB-SLAM's LoopClosing::CorrectLoop up to the essential graph):
// the current keyframe's covisible group and its points moved onto the loop, the matched and
// projected duplicates fused, connections updated and the loop edge added. Private to src/slam;
// call with the map's mutex held and local mapping stopped.
#include "essential_graph.hpp"
#include "loop_verification.hpp"

namespace orbgpu::slam::detail {

struct LoopCorrection {
  EssentialGraphInput graph;  // what the essential-graph optimization needs
  Rigid3 T_new_old;           // the group's move: corrected world <- old world
  int fused = 0;              // duplicates replaced by the loop side's points
  // Wall time of its steps: moving the group and its points, merging the verified matches,
  // fusing the loop side's points into the group, updating the group's connections.
  double move_ms = 0, merge_ms = 0, fuse_ms = 0, connections_ms = 0;
};

// `four_dof`: stereo-inertial with the IMU initialized; the move keeps gravity (yaw and translation
// only) and the corrected keyframes' velocities turn with it. Bumps the map's epoch.
LoopCorrection correct_loop(Map& map, KeyFrame& current, const LoopMatch& match, bool four_dof);

}  // namespace orbgpu::slam::detail
