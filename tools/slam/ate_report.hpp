#pragma once
// --gt: ATE of the camera trajectory against the sequence's ground truth (orbgpu_eval).
#include <string>
#include <vector>

#include "orbgpu/slam/slam_system.hpp"
#include "slam_run.hpp"

namespace orbgpu::tools {

// Fills summary.ate_rmse_m (SE(3) alignment, body frame), or summary.ate_note when the
// sequence has no usable ground truth.
void evaluate_against_ground_truth(const std::string& sequence, const std::vector<slam::PoseStamped>& camera,
                                   const slam::Rigid3& body_from_cam0, RunSummary& summary);

}  // namespace orbgpu::tools
