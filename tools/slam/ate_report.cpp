#include "ate_report.hpp"

#include <exception>

#include "orbgpu/eval/evaluation.hpp"
#include "orbgpu/eval/ground_truth.hpp"

namespace orbgpu::tools {

void evaluate_against_ground_truth(const std::string& sequence, const std::vector<slam::PoseStamped>& camera,
                                   const slam::Rigid3& body_from_cam0, RunSummary& summary) {
  try {
    const eval::GroundTruth gt = eval::read_ground_truth(sequence);
    eval::Trajectory estimate;
    for (const auto& p : camera) {
      eval::Pose pose = eval::Pose::Identity();
      pose.linear() = p.T_wc.R;
      pose.translation() = p.T_wc.t;
      estimate.timestamps.push_back(static_cast<double>(p.timestamp_ns) * 1e-9);
      estimate.poses.push_back(pose);
    }
    eval::Pose B = eval::Pose::Identity();
    B.linear() = body_from_cam0.R;
    B.translation() = body_from_cam0.t;
    const eval::Trajectory body = eval::camera_to_body(estimate, B);
    eval::EvaluationSettings settings;
    settings.alignment = eval::AlignmentKind::se3;
    const eval::Evaluation result = eval::evaluate(gt.file.trajectory, body, settings);
    summary.ate_rmse_m = result.ate.rmse;
    summary.ate_note = "ATE RMSE (SE(3), body frame) over " + std::to_string(result.ate.count) + " poses against " +
                       gt.description();
  } catch (const std::exception& e) {
    summary.ate_note = std::string("no ATE: ") + e.what();
  }
}

}  // namespace orbgpu::tools
