#pragma once
// A rotation + translation mapping points of frame B into frame A ("A_from_B").
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace orbgpu::synth {

inline constexpr double kPi = 3.14159265358979323846;

struct RigidTransform {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();

  Eigen::Vector3d operator*(const Eigen::Vector3d& point) const {
    return rotation * point + translation;
  }
  RigidTransform operator*(const RigidTransform& other) const {
    return {rotation * other.rotation, rotation * other.translation + translation};
  }
  RigidTransform inverse() const {
    const Eigen::Matrix3d inverse_rotation = rotation.transpose();
    return {inverse_rotation, -(inverse_rotation * translation)};
  }
  Eigen::Matrix4d matrix() const {
    Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
    m.topLeftCorner<3, 3>() = rotation;
    m.topRightCorner<3, 1>() = translation;
    return m;
  }
};

}  // namespace orbgpu::synth
