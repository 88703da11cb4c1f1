#pragma once
// The inertial-only MAP estimate of ORB-SLAM3's visual-inertial initialization, for stereo
// (scale known, fixed at 1): with the keyframes' camera poses fixed from the visual map, it
// estimates the gravity direction R_wg, each keyframe's velocity and one gyro and one accel bias
// shared by all keyframes, from the preintegrations between consecutive keyframes and priors on
// the biases (Campos et al., ORB-SLAM3, T-RO 2021, section V-B).
#include <string>
#include <vector>

#include <Eigen/Core>

#include "orbgpu/slam/imu_preintegration.hpp"
#include "orbgpu/slam/rigid.hpp"

namespace orbgpu::slam::detail {

struct InertialInitInput {
  std::vector<Rigid3> T_cw;  // the keyframes' camera poses in the visual world, in time order
  // preintegrations[k]: keyframe k to k + 1 (T_cw.size() - 1 of them; not owned, not modified).
  std::vector<const ImuPreintegration*> preintegrations;
  Rigid3 T_bc;  // body <- cam0
  ImuBias prior_bias;  // the prior's mean, also the initial guess
};

// When is the motion enough? Gravity, velocities and the gyro bias are observable from any
// stereo motion, but a constant accelerometer bias can only be told from the gravity direction
// when the body rotates (a body-fixed offset then turns in the world, gravity does not); without
// rotation the tilt error is |ba| / g (0.29 deg at the simulator's 0.05 m/s^2). Hence:
// span >= min_span_s, rotation >= min_rotation_rad (the largest angle between the first
// keyframe's body attitude and any other's) and acceleration >= min_acceleration (the RMS spread
// of the intervals' mean world specific force; with stereo's known scale it is not needed, so 0 by
// default).
struct InertialInitOptions {
  int min_keyframes = 3;
  double min_span_s = 1.0;
  double min_rotation_rad = 0.1;
  double min_acceleration = 0.0;  // m/s^2
  // Bias priors as ORB-SLAM3's first stereo initialization (InitializeIMU(1e2, 1e5)).
  double gyro_prior_information = 1e2;   // 1 / (rad/s)^2
  double accel_prior_information = 1e5;  // 1 / (m/s^2)^2
  // The keyframe poses are held fixed but are not exact. Their errors (per keyframe and axis)
  // enter each residual's covariance: over a short interval a millimetre of position error reads
  // as a large acceleration, which the IMU's own covariance alone would trust and put into the
  // accelerometer bias. 0 takes the poses as exact.
  double keyframe_position_sigma_m = 0.002;
  double keyframe_rotation_sigma_rad = 0.001;
  int max_iterations = 100;
  // Solves again, the preintegrations re-linearized (copies) at the estimate, while the bias
  // moved past ImuPreintegration's reintegration thresholds; at most this many extra solves.
  int max_relinearizations = 2;
};

struct InertialExcitation {
  int keyframes = 0;
  double span_s = 0;
  double rotation_rad = 0;
  double acceleration = 0;  // m/s^2
  bool sufficient = false;
  std::string reason;  // why not, empty when sufficient
};

struct InertialInitResult {
  bool success = false;
  std::string message;  // why not, or a summary of the solve
  InertialExcitation excitation;
  Eigen::Matrix3d R_wg = Eigen::Matrix3d::Identity();  // visual world <- gravity-aligned world
  std::vector<Eigen::Vector3d> velocities;             // v_wb per keyframe, visual world
  ImuBias bias;
  double initial_cost = 0, final_cost = 0;
  // The final inertial residuals' mean squared whitened norm per dimension (about 1 when the
  // noise model and the poses agree with the measurements).
  double normalized_cost = 0;
  int iterations = 0;
};

// Throws std::invalid_argument for inconsistent input (sizes, null or empty preintegrations,
// non-finite poses, fewer than two keyframes).
InertialExcitation measure_excitation(const InertialInitInput& input, const InertialInitOptions& options = {});

// The covariance (residual order: rotation, velocity, position) that the errors of two fixed
// keyframe poses dt apart add to an inertial residual between them.
Matrix9d fixed_pose_covariance(double dt, const InertialInitOptions& options);

// Deterministic (one thread, blocks added in keyframe order). Does not solve, and says why,
// when the excitation is not sufficient. Throws as measure_excitation.
InertialInitResult initialize_inertial(const InertialInitInput& input, const InertialInitOptions& options = {});

// The transform T_gw that takes the visual world into the gravity-aligned world (z up, gravity
// (0, 0, -9.81)): x_g = R_wg^T x_w. Poses become T_cw T_gw^-1, velocities R_wg^T v.
Rigid3 gravity_aligned_from_visual(const Eigen::Matrix3d& R_wg);

}  // namespace orbgpu::slam::detail
