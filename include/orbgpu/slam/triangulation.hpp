#pragma once
// Two-view linear triangulation (DLT, smallest singular vector).
#include <optional>

#include <Eigen/Core>

#include "orbgpu/slam/rigid.hpp"

namespace orbgpu::slam {

// x1, x2: normalized image coordinates (K^-1 applied) in cameras with poses T1_cw, T2_cw.
// std::nullopt when the homogeneous solution is at infinity.
std::optional<Eigen::Vector3d> triangulate(const Eigen::Vector2d& x1, const Eigen::Vector2d& x2,
                                           const Rigid3& T1_cw, const Rigid3& T2_cw);

}  // namespace orbgpu::slam
