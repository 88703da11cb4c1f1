#include "orbgpu/slam/triangulation.hpp"

#include <cmath>

#include <Eigen/SVD>

namespace orbgpu::slam {

namespace {
Eigen::Matrix<double, 3, 4> projection(const Rigid3& T) {
  Eigen::Matrix<double, 3, 4> P;
  P.leftCols<3>() = T.R;
  P.col(3) = T.t;
  return P;
}
}  // namespace

std::optional<Eigen::Vector3d> triangulate(const Eigen::Vector2d& x1, const Eigen::Vector2d& x2,
                                           const Rigid3& T1_cw, const Rigid3& T2_cw) {
  const Eigen::Matrix<double, 3, 4> P1 = projection(T1_cw), P2 = projection(T2_cw);
  Eigen::Matrix4d A;
  A.row(0) = x1.x() * P1.row(2) - P1.row(0);
  A.row(1) = x1.y() * P1.row(2) - P1.row(1);
  A.row(2) = x2.x() * P2.row(2) - P2.row(0);
  A.row(3) = x2.y() * P2.row(2) - P2.row(1);
  Eigen::JacobiSVD<Eigen::Matrix4d> svd(A, Eigen::ComputeFullV);
  const Eigen::Vector4d h = svd.matrixV().col(3);
  if (std::abs(h(3)) < 1e-12) return std::nullopt;
  return Eigen::Vector3d(h.head<3>() / h(3));
}

}  // namespace orbgpu::slam
