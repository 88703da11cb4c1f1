#pragma once
// Whitened reprojection residuals of a point seen by a pinhole stereo camera whose pose is
// parameterized as a left update (rotation vector w, translation d) of a fixed pose (R0, t0):
// p_c = exp(w) (R0 X + t0) + d. Templated for Ceres' automatic differentiation.
#include <ceres/rotation.h>

#include "orbgpu/slam/detail_ba_types.hpp"

namespace orbgpu::slam::detail {

template <class T>
void residuals(const Observation& o, const T* p_cam_before_update, const T* pose, T* r, bool stereo) {
  T p[3];
  ceres::AngleAxisRotatePoint(pose, p_cam_before_update, p);
  p[0] += pose[3];
  p[1] += pose[4];
  p[2] += pose[5];
  const T inv_z = T(1.0) / p[2];
  const T u = T(o.fx) * p[0] * inv_z + T(o.cx);
  const T v = T(o.fy) * p[1] * inv_z + T(o.cy);
  r[0] = T(o.sqrt_info) * (u - T(o.u));
  r[1] = T(o.sqrt_info) * (v - T(o.v));
  if (stereo) r[2] = T(o.sqrt_info) * (u - T(o.bf) * inv_z - T(o.ur));
}

// Pose only: the point's camera coordinates under (R0, t0) are constant.
struct PoseOnlyCost {
  Observation o;
  double y[3];
  bool stereo;
  template <class T>
  bool operator()(const T* pose, T* r) const {
    const T yy[3] = {T(y[0]), T(y[1]), T(y[2])};
    residuals(o, yy, pose, r, stereo);
    return true;
  }
};

// Pose and point: X is a parameter, (R0, t0) the keyframe's pose before the solve.
struct PosePointCost {
  Observation o;
  double R0[9];  // row-major
  double t0[3];
  bool stereo;
  template <class T>
  bool operator()(const T* pose, const T* X, T* r) const {
    T y[3];
    for (int k = 0; k < 3; ++k) y[k] = T(R0[3 * k]) * X[0] + T(R0[3 * k + 1]) * X[1] + T(R0[3 * k + 2]) * X[2] + T(t0[k]);
    residuals(o, y, pose, r, stereo);
    return true;
  }
};

}  // namespace orbgpu::slam::detail
