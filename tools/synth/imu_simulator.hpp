#pragma once
// IMU measurements and ground truth sampled from an analytic Trajectory. The IMU frame
// S coincides with the body frame B; gravity is -z in the world frame R.
#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "synth/trajectory.hpp"

namespace orbgpu::synth {

inline constexpr double kGravity = 9.81;

/// Continuous-time noise parameters (defaults: EuRoC's ADIS16448 sensor.yaml).
struct ImuNoiseModel {
  double gyroscope_noise_density = 1.6968e-04;      ///< rad / s / sqrt(Hz)
  double gyroscope_random_walk = 1.9393e-05;        ///< rad / s^2 / sqrt(Hz)
  double accelerometer_noise_density = 2.0000e-3;   ///< m / s^2 / sqrt(Hz)
  double accelerometer_random_walk = 3.0000e-3;     ///< m / s^3 / sqrt(Hz)
  double initial_gyroscope_bias_sigma = 0.01;       ///< rad / s
  double initial_accelerometer_bias_sigma = 0.05;   ///< m / s^2
};

struct ImuMeasurement {
  std::int64_t timestamp_ns = 0;
  Eigen::Vector3d gyro;   ///< w_RS_S + bias + noise
  Eigen::Vector3d accel;  ///< a_RS_S = R_SR (a_R - g_R) + bias + noise
};

struct GroundTruthSample {
  std::int64_t timestamp_ns = 0;
  Eigen::Vector3d position;
  Eigen::Quaterniond orientation;  ///< q_RS
  Eigen::Vector3d velocity;
  Eigen::Vector3d gyro_bias;
  Eigen::Vector3d accel_bias;
};

struct InertialData {
  std::vector<ImuMeasurement> imu;
  std::vector<GroundTruthSample> ground_truth;  ///< same timestamps as imu
};

struct ImuSimulationOptions {
  bool noise = true;  ///< false: exact measurements and zero biases
  ImuNoiseModel model;
  std::uint64_t seed = 0;
};

/// Samples the trajectory at `timestamps` (times relative to `start_ns`).
InertialData simulate_imu(const Trajectory& trajectory, std::int64_t start_ns,
                          const std::vector<std::int64_t>& timestamps,
                          const ImuSimulationOptions& options);

}  // namespace orbgpu::synth
