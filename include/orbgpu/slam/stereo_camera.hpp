#pragma once
// The rectified stereo pinhole rig the SLAM system runs on (ORB-SLAM's Camera.* and bf).
#include <Eigen/Core>

namespace orbgpu::slam {

struct StereoCamera {
  double fx = 0, fy = 0, cx = 0, cy = 0;
  double bf = 0;  // baseline [m] times fx
  int width = 0, height = 0;

  double baseline() const { return bf / fx; }
  // Throws std::invalid_argument unless focal lengths, bf and the size are positive and finite.
  void validate() const;
  Eigen::Vector2d project(const Eigen::Vector3d& p_c) const {
    return {fx * p_c.x() / p_c.z() + cx, fy * p_c.y() / p_c.z() + cy};
  }
  // The column of the point in the right image.
  double project_right(const Eigen::Vector3d& p_c) const { return project(p_c).x() - bf / p_c.z(); }
  Eigen::Vector3d unproject(double u, double v, double z) const {
    return {(u - cx) * z / fx, (v - cy) * z / fy, z};
  }
  bool in_image(double u, double v) const { return u >= 0 && v >= 0 && u < width && v < height; }
};

}  // namespace orbgpu::slam
