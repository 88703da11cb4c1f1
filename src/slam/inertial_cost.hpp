#pragma once
// Ceres cost functions of the inertial terms (ORB-SLAM3's EdgeInertial, EdgeInertialGS,
// EdgeGyroRW / EdgeAccRW, EdgePriorGyro / EdgePriorAcc), with analytic Jacobians.
//
// Camera poses are the SLAM optimizers' parameter blocks: a 6-vector left update (rotation
// vector w, translation d) of a fixed pose T0_cw, T_cw = (exp(w) R0, exp(w) t0 + d), as in
// reprojection_cost.hpp; so visual and inertial terms share them. The body pose is
// T_wb = T_cw^-1 T_cb with T_cb = T_bc^-1 constant. Velocities are v_wb in the world; biases are
// 3-vectors (gyro, accel). World gravity is (0, 0, -9.81) unless a gravity-direction block says
// otherwise.
#include <Eigen/Core>
#include <ceres/sized_cost_function.h>

#include "orbgpu/slam/imu_preintegration.hpp"
#include "orbgpu/slam/rigid.hpp"

namespace orbgpu::slam::detail {

// What an inertial residual needs of a preintegration (a value copy, no reference kept).
struct PreintegratedDeltas {
  double dt = 0;
  Eigen::Matrix3d dR, JRg, JVg, JVa, JPg, JPa;
  Eigen::Vector3d dV, dP;
  ImuBias linearization_bias;
  Matrix9d sqrt_information;  // S with S^T S = information()
  // Throws std::invalid_argument for an empty preintegration.
  static PreintegratedDeltas of(const ImuPreintegration& p);
  // Whitened by the inverse of the deltas' covariance plus `added_covariance` (9x9, positive
  // semi-definite: the noise of what the residual is conditioned on, e.g. fixed poses).
  static PreintegratedDeltas of(const ImuPreintegration& p, const Matrix9d& added_covariance);
};

// S with S^T S = info, for a symmetric positive semi-definite info (eigen-decomposition).
Matrix9d square_root_information(const Matrix9d& info);

// The body pose of a camera pose block, with the Jacobians of its right rotation perturbation
// (R_wb <- R_wb Exp(phi)) and of its world position with respect to the block's 6 parameters.
struct BodyPose {
  Eigen::Matrix3d R_wb;
  Eigen::Vector3d p_wb;
  Eigen::Matrix<double, 3, 6> dphi_dupdate, dp_dupdate;
};
BodyPose body_pose(const Rigid3& T0_cw, const double* update, const Rigid3& T_cb);

// Residual 9 (rotation, velocity, position; Forster eq. 45), whitened.
// Blocks: pose i [6], velocity i [3], gyro bias i [3], accel bias i [3], pose j [6], velocity j [3].
class InertialCost final : public ceres::SizedCostFunction<9, 6, 3, 3, 3, 6, 3> {
 public:
  InertialCost(const ImuPreintegration& preintegration, const Rigid3& T0_cw_i, const Rigid3& T0_cw_j, const Rigid3& T_bc);
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override;

 private:
  PreintegratedDeltas d_;
  Rigid3 T0_i_, T0_j_, T_cb_;
};

// The initializer's variant: body poses fixed, gravity g = R_wg (0, 0, -9.81) with
// R_wg = R_wg0 Exp((a, b, 0)): a 2-DoF update (rotation about gravity is unobservable).
// Blocks: velocity i [3], velocity j [3], gyro bias [3], accel bias [3], gravity update (a, b) [2].
// `pose_covariance` (9x9, residual order) is the part of the residual's covariance that comes
// from the fixed poses' own errors; zero: the poses are taken as exact.
class InertialGravityCost final : public ceres::SizedCostFunction<9, 3, 3, 3, 3, 2> {
 public:
  InertialGravityCost(const ImuPreintegration& preintegration, const Rigid3& T_wb_i, const Rigid3& T_wb_j, const Eigen::Matrix3d& R_wg0,
                      const Matrix9d& pose_covariance = Matrix9d::Zero());
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override;

 private:
  PreintegratedDeltas d_;
  Rigid3 T_wb_i_, T_wb_j_;
  Eigen::Matrix3d R_wg0_;
};

// R_wg0 Exp((a, b, 0)).
Eigen::Matrix3d gravity_rotation(const Eigen::Matrix3d& R_wg0, const double* ab);

// Bias random walk between consecutive keyframes, whitened by the walk accumulated over the
// preintegrated interval: residual 6 = (bg_j - bg_i, ba_j - ba_i).
// Blocks: gyro bias i [3], accel bias i [3], gyro bias j [3], accel bias j [3].
class BiasWalkCost final : public ceres::SizedCostFunction<6, 3, 3, 3, 3> {
 public:
  explicit BiasWalkCost(const ImuPreintegration& preintegration);
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override;

 private:
  double sqrt_info_gyro_, sqrt_info_accel_;
};

// A prior on one bias (gyro or accel): residual 3 = sqrt(information) (b - prior).
class BiasPriorCost final : public ceres::SizedCostFunction<3, 3> {
 public:
  // Throws std::invalid_argument unless information is positive and finite.
  BiasPriorCost(const Eigen::Vector3d& prior, double information);
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override;

 private:
  Eigen::Vector3d prior_;
  double sqrt_info_;
};

// A prior on a frame's whole navigation state (ORB-SLAM3's EdgePriorPoseImu, the previous
// frame's marginal in inertial pose optimization): residual 15 =
// (Log(R_prior^T R_wb), R_prior^T (p_wb - p_prior), v - v_prior, bg - bg_prior, ba - ba_prior),
// whitened with `information` in that order (rotation as a right perturbation of R_wb, position
// in the prior's body axes).
// Blocks: pose [6] (the camera pose update of T0_cw), velocity [3], gyro bias [3], accel bias [3].
class NavStatePriorCost final : public ceres::SizedCostFunction<15, 6, 3, 3, 3> {
 public:
  // Throws std::invalid_argument for a non-finite prior or information.
  NavStatePriorCost(const NavState& prior, const Matrix15d& information, const Rigid3& T0_cw, const Rigid3& T_bc);
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override;

 private:
  NavState prior_;
  Matrix15d sqrt_info_;
  Rigid3 T0_, T_cb_;
};

}  // namespace orbgpu::slam::detail
