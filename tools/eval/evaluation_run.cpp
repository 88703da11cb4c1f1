#include "evaluation_run.hpp"

#include <stdexcept>

#include "common/tool_error.hpp"
#include "orbgpu/io/euroc.hpp"

namespace orbgpu::eval_tool {

EvaluationRun run_evaluation(const EvalOptions& options) {
  EvaluationRun run;
  try {
    run.ground_truth = eval::read_ground_truth(options.ground_truth);
  } catch (const io::DatasetError& e) {
    tools::usage_error(std::string("ground truth: ") + e.what());
  }
  std::optional<eval::Pose> body_from_camera;
  if (options.body_frame) {
    if (!run.ground_truth.mav0) {
      tools::usage_error("--body-frame needs an EuRoC/ASL sequence folder as GROUND_TRUTH (for mav0/cam0/sensor.yaml)");
    }
    try {
      body_from_camera = eval::read_body_from_camera(*run.ground_truth.mav0);
    } catch (const io::DatasetError& e) {
      tools::usage_error(e.what());
    }
  }
  for (const auto& path : options.estimates) {
    EstimateRun estimate;
    try {
      estimate.file = eval::read_trajectory_file(path);
    } catch (const io::DatasetError& e) {
      tools::usage_error(std::string("estimate: ") + e.what());
    }
    const eval::Trajectory poses = body_from_camera ? eval::camera_to_body(estimate.file.trajectory, *body_from_camera)
                                                    : estimate.file.trajectory;
    try {
      estimate.evaluation = eval::evaluate(run.ground_truth.file.trajectory, poses, options.settings);
    } catch (const std::invalid_argument& e) {
      tools::usage_error(path.string() + ": " + e.what());
    }
    run.estimates.push_back(std::move(estimate));
  }
  return run;
}

}  // namespace orbgpu::eval_tool
