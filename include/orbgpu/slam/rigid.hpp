#pragma once
// A rigid transform x' = R x + t (SE(3)), the pose type of the SLAM system. Poses are stored
// as T_cw: world point -> camera point.
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace orbgpu::slam {

struct Rigid3 {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d t = Eigen::Vector3d::Zero();

  static Rigid3 identity() { return {}; }
  Eigen::Vector3d operator*(const Eigen::Vector3d& x) const { return R * x + t; }
  Rigid3 operator*(const Rigid3& o) const { return {R * o.R, R * o.t + t}; }
  Rigid3 inverse() const { return {R.transpose(), -(R.transpose() * t)}; }
  // The camera centre in the world frame when this is T_cw.
  Eigen::Vector3d centre() const { return -(R.transpose() * t); }
};

// exp of a rotation vector (Rodrigues).
Eigen::Matrix3d so3_exp(const Eigen::Vector3d& omega);
// Left-multiplies the update: exp(omega), delta_t applied after this pose (T <- dT * T).
Rigid3 apply_left_update(const Rigid3& pose, const Eigen::Vector3d& omega, const Eigen::Vector3d& delta_t);
// Projects R onto SO(3) (the nearest rotation, via SVD) to stop drift of composed poses.
Eigen::Matrix3d orthonormalize(const Eigen::Matrix3d& R);

}  // namespace orbgpu::slam
