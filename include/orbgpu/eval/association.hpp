#pragma once
// Pairs the poses of a ground truth and an estimate.
#include <cstddef>
#include <vector>

#include "orbgpu/eval/trajectory.hpp"

namespace orbgpu::eval {

/// Matched poses: ground_truth.poses[i] belongs with estimate.poses[i].
struct Association {
  Trajectory ground_truth;
  Trajectory estimate;
  std::vector<std::size_t> ground_truth_index;  ///< Index of each pair in the input trajectories.
  std::vector<std::size_t> estimate_index;

  std::size_t size() const noexcept { return ground_truth.size(); }
};

/// Timed trajectories: every pose of the one with fewer poses (the estimate when equal) is paired
/// with the nearest-in-time pose of the other if they differ by at most `max_diff` seconds (the
/// earlier one on a tie), as evo does. Frame-indexed trajectories pair by index up to the shorter
/// length. Throws std::invalid_argument when nothing matches or a timed trajectory meets an
/// indexed one.
Association associate(const Trajectory& ground_truth, const Trajectory& estimate, double max_diff);

}  // namespace orbgpu::eval
