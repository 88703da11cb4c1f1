#pragma once
// Reading the inputs of orbgpu-eval and evaluating every estimate.
#include <vector>

#include "eval_options.hpp"
#include "orbgpu/eval/evaluation.hpp"
#include "orbgpu/eval/ground_truth.hpp"

namespace orbgpu::eval_tool {

struct EstimateRun {
  eval::TrajectoryFile file;
  eval::Evaluation evaluation;
};

struct EvaluationRun {
  eval::GroundTruth ground_truth;
  std::vector<EstimateRun> estimates;  ///< In command-line order.
};

/// Throws tools::ToolError (status 2) naming the input for unreadable files and for
/// trajectories that cannot be associated or aligned.
EvaluationRun run_evaluation(const EvalOptions& options);

}  // namespace orbgpu::eval_tool
