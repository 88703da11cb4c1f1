#include "orbgpu/slam/rigid.hpp"

#include <cmath>

#include <Eigen/SVD>

namespace orbgpu::slam {

Eigen::Matrix3d so3_exp(const Eigen::Vector3d& omega) {
  const double theta = omega.norm();
  Eigen::Matrix3d K;
  K << 0, -omega.z(), omega.y(), omega.z(), 0, -omega.x(), -omega.y(), omega.x(), 0;
  if (theta < 1e-10) return Eigen::Matrix3d::Identity() + K;
  const double a = std::sin(theta) / theta;
  const double b = (1.0 - std::cos(theta)) / (theta * theta);
  return Eigen::Matrix3d::Identity() + a * K + b * K * K;
}

Rigid3 apply_left_update(const Rigid3& pose, const Eigen::Vector3d& omega, const Eigen::Vector3d& delta_t) {
  const Eigen::Matrix3d dR = so3_exp(omega);
  return {orthonormalize(dR * pose.R), dR * pose.t + delta_t};
}

Eigen::Matrix3d orthonormalize(const Eigen::Matrix3d& R) {
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(R, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d out = svd.matrixU() * svd.matrixV().transpose();
  if (out.determinant() < 0) {
    Eigen::Matrix3d U = svd.matrixU();
    U.col(2) *= -1;
    out = U * svd.matrixV().transpose();
  }
  return out;
}

}  // namespace orbgpu::slam
