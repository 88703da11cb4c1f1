#include "synth/imu_simulator.hpp"

#include <cmath>

#include "synth/random.hpp"
#include "synth/timeline.hpp"

namespace orbgpu::synth {
namespace {

Eigen::Vector3d gaussian_vector(Random& random, double sigma) {
  const double x = random.gaussian();
  const double y = random.gaussian();
  const double z = random.gaussian();
  return sigma * Eigen::Vector3d(x, y, z);
}

}  // namespace

InertialData simulate_imu(const Trajectory& trajectory, std::int64_t start_ns,
                          const std::vector<std::int64_t>& timestamps,
                          const ImuSimulationOptions& options) {
  const ImuNoiseModel& model = options.model;
  Random random = Random::stream(options.seed, 0x696d75u);
  Eigen::Vector3d gyro_bias = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_bias = Eigen::Vector3d::Zero();
  if (options.noise) {
    gyro_bias = gaussian_vector(random, model.initial_gyroscope_bias_sigma);
    accel_bias = gaussian_vector(random, model.initial_accelerometer_bias_sigma);
  }
  const Eigen::Vector3d gravity(0, 0, -kGravity);

  InertialData data;
  data.imu.reserve(timestamps.size());
  data.ground_truth.reserve(timestamps.size());
  for (std::size_t k = 0; k < timestamps.size(); ++k) {
    const std::int64_t timestamp = timestamps[k];
    const BodyState state = trajectory.state(seconds_since(start_ns, timestamp));
    if (options.noise && k > 0) {
      // Biases diffuse as a Wiener process; white noise is scaled to the sample period.
      const double dt = seconds_since(timestamps[k - 1], timestamp);
      gyro_bias += gaussian_vector(random, model.gyroscope_random_walk * std::sqrt(dt));
      accel_bias += gaussian_vector(random, model.accelerometer_random_walk * std::sqrt(dt));
    }
    ImuMeasurement measurement;
    measurement.timestamp_ns = timestamp;
    measurement.gyro = state.angular_velocity + gyro_bias;
    measurement.accel = state.rotation.transpose() * (state.acceleration - gravity) + accel_bias;
    if (options.noise) {
      const double dt = k + 1 < timestamps.size()
                            ? seconds_since(timestamp, timestamps[k + 1])
                            : (k > 0 ? seconds_since(timestamps[k - 1], timestamp) : 0.005);
      measurement.gyro += gaussian_vector(random, model.gyroscope_noise_density / std::sqrt(dt));
      measurement.accel +=
          gaussian_vector(random, model.accelerometer_noise_density / std::sqrt(dt));
    }
    data.imu.push_back(measurement);

    GroundTruthSample truth;
    truth.timestamp_ns = timestamp;
    truth.position = state.position;
    truth.orientation = Eigen::Quaterniond(state.rotation).normalized();
    // Keep the quaternion sign continuous (starting with w >= 0) for easy interpolation.
    const bool flip = data.ground_truth.empty()
                          ? truth.orientation.w() < 0
                          : truth.orientation.dot(data.ground_truth.back().orientation) < 0;
    if (flip) truth.orientation.coeffs() *= -1;
    truth.velocity = state.velocity;
    truth.gyro_bias = gyro_bias;
    truth.accel_bias = accel_bias;
    data.ground_truth.push_back(truth);
  }
  return data;
}

}  // namespace orbgpu::synth
