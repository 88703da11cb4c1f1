#pragma once
// The KITTI odometry benchmark's relative error (t_rel, r_rel), re-derived from its rules:
//  * path length along the ground truth: d_0 = 0, d_k = d_{k-1} + |p_k - p_{k-1}|;
//  * a segment starts at every `step`-th pose f and, for each window length L, ends at the first
//    pose l with d_l > d_f + L (none: no segment for that f and L);
//  * its error is E = (P_f^-1 P_l)^-1 (Q_f^-1 Q_l) (P estimate, Q ground truth), giving
//    t = |translation(E)| / L and r = angle(E) / L;
//  * t_rel and r_rel are the means of t and r over all segments of all lengths.
#include <cstddef>
#include <optional>
#include <vector>

#include "orbgpu/eval/trajectory.hpp"

namespace orbgpu::eval {

struct KittiWindows {
  std::vector<double> lengths{100, 200, 300, 400, 500, 600, 700, 800};  ///< metres
  std::size_t step = 10;  ///< frames between segment starts
};

/// Windows min, 2 min, ... up to max (the devkit's are 100:800). Throws std::invalid_argument
/// unless 0 < min <= max.
KittiWindows scaled_kitti_windows(double min_length, double max_length);

struct KittiSegment {
  std::size_t first = 0, last = 0;
  double length = 0;       ///< window length L, metres
  double translation = 0;  ///< |t| / L
  double rotation = 0;     ///< angle / L, radians per metre
};

/// Mean errors of the segments of one window length.
struct KittiLengthError {
  double length = 0;
  std::size_t segments = 0;
  double t_rel = 0;  ///< percent
  double r_rel = 0;  ///< degrees per 100 m
};

struct KittiError {
  std::vector<KittiSegment> segments;
  std::vector<KittiLengthError> per_length;  ///< lengths that have segments, ascending
  /// Means over all segments; empty when the trajectory is shorter than every window.
  std::optional<double> t_rel;  ///< percent
  std::optional<double> r_rel;  ///< degrees per 100 m
};

KittiError kitti_error(const Trajectory& ground_truth, const Trajectory& estimate,
                       const KittiWindows& windows = {});

}  // namespace orbgpu::eval
