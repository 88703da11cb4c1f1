#pragma once
// One estimate against the ground truth: association, alignment and every metric.
#include <cstddef>
#include <optional>
#include <vector>

#include "orbgpu/eval/alignment.hpp"
#include "orbgpu/eval/association.hpp"
#include "orbgpu/eval/kitti_error.hpp"
#include "orbgpu/eval/pose_errors.hpp"
#include "orbgpu/eval/statistics.hpp"

namespace orbgpu::eval {

struct EvaluationSettings {
  AlignmentKind alignment = AlignmentKind::se3;
  std::size_t align_first = 0;  ///< Align on the first N matched poses (0: all).
  double max_diff = 0.01;       ///< Association tolerance in seconds.
  RpeSettings rpe;
  KittiWindows kitti;
};

struct Evaluation {
  Association pairs;        ///< Matched poses; pairs.estimate is before alignment.
  Similarity alignment;     ///< Applied to the estimate.
  Trajectory aligned;       ///< The matched estimate after alignment.
  std::vector<double> ate_errors;  ///< Per matched pose, metres.
  ErrorStatistics ate;
  std::optional<ErrorStatistics> rpe_translation;  ///< Empty when no pair fits the delta.
  std::optional<ErrorStatistics> rpe_rotation_deg;
  KittiError kitti;         ///< On the aligned estimate.
};

/// Throws std::invalid_argument when the trajectories cannot be associated or aligned.
Evaluation evaluate(const Trajectory& ground_truth, const Trajectory& estimate,
                    const EvaluationSettings& settings);

}  // namespace orbgpu::eval
