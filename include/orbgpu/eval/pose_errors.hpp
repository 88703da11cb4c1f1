#pragma once
// Absolute and relative pose errors of paired (associated and aligned) trajectories.
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "orbgpu/eval/trajectory.hpp"

namespace orbgpu::eval {

/// |p_gt_i - p_est_i| for every pair (the ATE's per-pose errors), in metres.
std::vector<double> absolute_translation_errors(const Trajectory& ground_truth,
                                                const Trajectory& estimate);

enum class DeltaUnit { frames, metres };
std::string to_string(DeltaUnit unit);
/// Parses "frames" or "m"; throws std::invalid_argument otherwise.
DeltaUnit parse_delta_unit(const std::string& text);

struct RpeSettings {
  double delta = 1;
  DeltaUnit unit = DeltaUnit::frames;
};

/// Consecutive, non-overlapping pairs (i, j) of pose indices `delta` apart: in frames, or in
/// metres travelled along `path` (a pair ends at the first pose where the distance since the
/// pair's start reaches delta), as evo's consecutive-pairs mode does. Throws for delta <= 0.
std::vector<std::pair<std::size_t, std::size_t>> relative_pairs(const Trajectory& path,
                                                                const RpeSettings& settings);

struct RelativeErrors {
  std::vector<double> translation;  ///< metres
  std::vector<double> rotation_deg;
};

/// For each pair the error E = (Q_i^-1 Q_j)^-1 (P_i^-1 P_j) of ground truth Q and estimate P:
/// its translation norm and rotation angle. Pairs are taken along the estimate (evo's default).
RelativeErrors relative_errors(const Trajectory& ground_truth, const Trajectory& estimate,
                               const RpeSettings& settings);

}  // namespace orbgpu::eval
