#pragma once
// Pose-only optimization of a frame against its matched map points (Ceres): stereo matches give
// 3-DoF residuals (u, v, u_right), the others 2-DoF, each whitened by its octave's sigma. Four
// rounds of ten iterations; after each, observations whose chi-square exceeds 5.991 (mono) /
// 7.815 (stereo) become outliers and are left out of the next; Huber cost in the first two.
#include "orbgpu/slam/frame.hpp"

namespace orbgpu::slam {

constexpr double kChi2Mono = 5.991;
constexpr double kChi2Stereo = 7.815;

// Refines frame.T_cw and sets frame.outlier for matched keypoints. Returns the number of
// inliers (0 and the pose untouched with fewer than three matches).
int optimize_pose(Frame& frame);

}  // namespace orbgpu::slam
