#pragma once
// Analytic body trajectories for the inertial tests: positions and Euler angles are sums of
// sinusoids, so velocity, acceleration and body rate are exact, and so are the IMU samples and
// the preintegrated deltas between two times.
#include <array>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "orbgpu/slam/imu_preintegration.hpp"
#include "orbgpu/slam/imu_types.hpp"

namespace orbgpu::slam::testing {

struct Wave {
  double amplitude, omega, phase;  // amplitude * sin(omega t + phase)
};

// offset + slope t + sum of waves, with its first and second derivatives.
struct Signal {
  double offset = 0;
  std::vector<Wave> waves;
  double slope = 0;
  double value(double t) const {
    double s = offset + slope * t;
    for (const Wave& w : waves) s += w.amplitude * std::sin(w.omega * t + w.phase);
    return s;
  }
  double d1(double t) const {
    double s = slope;
    for (const Wave& w : waves) s += w.amplitude * w.omega * std::cos(w.omega * t + w.phase);
    return s;
  }
  double d2(double t) const {
    double s = 0;
    for (const Wave& w : waves) s -= w.amplitude * w.omega * w.omega * std::sin(w.omega * t + w.phase);
    return s;
  }
};

struct BodyTruth {
  Eigen::Matrix3d R_wb;
  Eigen::Vector3d p, v, a;    // world
  Eigen::Vector3d omega_b;    // body rate, body frame
};

// p(t) = (x, y, z)(t); R_wb = Rz(yaw) Ry(pitch) Rx(roll).
struct AnalyticTrajectory {
  std::array<Signal, 3> position;
  Signal yaw, pitch, roll;

  BodyTruth at(double t) const {
    BodyTruth s;
    for (int k = 0; k < 3; ++k) {
      s.p(k) = position[static_cast<std::size_t>(k)].value(t);
      s.v(k) = position[static_cast<std::size_t>(k)].d1(t);
      s.a(k) = position[static_cast<std::size_t>(k)].d2(t);
    }
    const double y = yaw.value(t), p = pitch.value(t), r = roll.value(t);
    const double yd = yaw.d1(t), pd = pitch.d1(t), rd = roll.d1(t);
    const Eigen::Matrix3d Rz = Eigen::AngleAxisd(y, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const Eigen::Matrix3d Ry = Eigen::AngleAxisd(p, Eigen::Vector3d::UnitY()).toRotationMatrix();
    const Eigen::Matrix3d Rx = Eigen::AngleAxisd(r, Eigen::Vector3d::UnitX()).toRotationMatrix();
    s.R_wb = Rz * Ry * Rx;
    // R^T dR/dt for Z-Y-X Euler angles.
    s.omega_b = {rd - yd * std::sin(p), pd * std::cos(r) + yd * std::sin(r) * std::cos(p), -pd * std::sin(r) + yd * std::cos(r) * std::cos(p)};
    return s;
  }

  // An exact sample (plus the bias): gyro = body rate, accel = R_wb^T (a - g).
  ImuMeasurement sample(std::int64_t t_ns, const ImuBias& bias = {}) const {
    const BodyTruth s = at(static_cast<double>(t_ns) * 1e-9);
    ImuMeasurement m;
    m.timestamp_ns = t_ns;
    m.gyro = s.omega_b + bias.gyro;
    m.accel = s.R_wb.transpose() * (s.a - gravity_vector()) + bias.accel;
    return m;
  }

  // Samples every period_ns from first_ns through last_ns; with `noise`, each sample gets white
  // noise of the discrete sigmas of `noise` (its rate should be 1e9 / period_ns).
  ImuMeasurements samples(std::int64_t first_ns, std::int64_t last_ns, std::int64_t period_ns, const ImuBias& bias = {},
                          const ImuNoise* noise = nullptr, std::mt19937_64* rng = nullptr) const {
    ImuMeasurements out;
    std::normal_distribution<double> n(0.0, 1.0);
    for (std::int64_t t = first_ns; t <= last_ns; t += period_ns) {
      ImuMeasurement m = sample(t, bias);
      if (noise) {
        for (int k = 0; k < 3; ++k) m.gyro(k) += noise->gyro_sigma() * n(*rng);
        for (int k = 0; k < 3; ++k) m.accel(k) += noise->accel_sigma() * n(*rng);
      }
      out.push_back(m);
    }
    return out;
  }
};

// The true preintegrated deltas between t0 and t1 (Forster eq. 33).
struct TrueDeltas {
  Eigen::Matrix3d dR;
  Eigen::Vector3d dV, dP;
};
inline TrueDeltas true_deltas(const AnalyticTrajectory& traj, double t0, double t1) {
  const BodyTruth i = traj.at(t0), j = traj.at(t1);
  const double dt = t1 - t0;
  const Eigen::Vector3d g = gravity_vector();
  return {i.R_wb.transpose() * j.R_wb, i.R_wb.transpose() * (j.v - i.v - g * dt),
          i.R_wb.transpose() * (j.p - i.p - i.v * dt - 0.5 * g * dt * dt)};
}

// A handheld-like motion: about 1 rad/s of body rate at most, a few m/s^2 of acceleration.
inline AnalyticTrajectory wavy_trajectory() {
  AnalyticTrajectory t;
  t.position[0] = {0.3, {{0.4, 2.1, 0.3}, {0.1, 5.3, 1.1}}};
  t.position[1] = {-0.2, {{0.3, 1.7, 2.0}, {0.08, 4.1, 0.4}}};
  t.position[2] = {1.5, {{0.15, 2.9, 0.7}, {0.05, 6.2, 2.5}}};
  t.yaw = {0.4, {{0.5, 0.9, 0.2}, {0.1, 2.3, 1.3}}};
  t.pitch = {0.05, {{0.25, 1.3, 0.9}, {0.05, 3.1, 0.1}}};
  t.roll = {-0.1, {{0.2, 1.1, 2.2}, {0.04, 3.7, 0.6}}};
  return t;
}

// A body moving at a constant velocity (0.8 m/s) at a fixed tilted attitude.
inline AnalyticTrajectory constant_velocity_trajectory() {
  AnalyticTrajectory t;
  t.position = {Signal{0.5, {}, 0.6}, Signal{-0.3, {}, -0.5}, Signal{1.2, {}, 0.1}};
  t.yaw = {0.7, {}};
  t.pitch = {0.1, {}};
  t.roll = {-0.05, {}};
  return t;
}

// A body at rest at a tilted attitude.
inline AnalyticTrajectory static_trajectory() {
  AnalyticTrajectory t;
  t.position = {Signal{0.5, {}}, Signal{-0.3, {}}, Signal{1.2, {}}};
  t.yaw = {0.7, {}};
  t.pitch = {0.1, {}};
  t.roll = {-0.05, {}};
  return t;
}

}  // namespace orbgpu::slam::testing
