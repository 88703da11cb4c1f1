#include "orbgpu/eval/evaluation.hpp"

namespace orbgpu::eval {

Evaluation evaluate(const Trajectory& ground_truth, const Trajectory& estimate, const EvaluationSettings& settings) {
  Evaluation result;
  result.pairs = associate(ground_truth, estimate, settings.max_diff);
  result.alignment = align(result.pairs.ground_truth, result.pairs.estimate, settings.alignment, settings.align_first);
  result.aligned = transformed(result.pairs.estimate, result.alignment);
  result.ate_errors = absolute_translation_errors(result.pairs.ground_truth, result.aligned);
  result.ate = summarize(result.ate_errors);
  const RelativeErrors relative = relative_errors(result.pairs.ground_truth, result.aligned, settings.rpe);
  if (!relative.translation.empty()) {
    result.rpe_translation = summarize(relative.translation);
    result.rpe_rotation_deg = summarize(relative.rotation_deg);
  }
  result.kitti = kitti_error(result.pairs.ground_truth, result.aligned, settings.kitti);
  return result;
}

}  // namespace orbgpu::eval
