// CameraCalibration / ImuCalibration from EuRoC sensor.yaml files.
#include <algorithm>
#include <cmath>

#include "orbgpu/io/euroc.hpp"
#include "sensor_yaml.hpp"

namespace orbgpu::io {
namespace {

std::array<double, 16> read_T_BS(const detail::SensorYaml& yaml) {
  std::array<double, 16> T{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  if (yaml.has("T_BS.data")) {
    const std::vector<double> values = yaml.numbers("T_BS.data", 16);
    std::copy(values.begin(), values.end(), T.begin());
  }
  return T;
}

}  // namespace

CameraCalibration read_camera_yaml(const std::filesystem::path& file) {
  const detail::SensorYaml yaml(file);
  CameraCalibration calibration;
  const std::vector<double> resolution = yaml.numbers("resolution", 2);
  // Checked before converting: a double outside int's range (or NaN) converted to int is
  // undefined behaviour (found by fuzzing).
  for (const double side : resolution) {
    if (!(side >= 1.0 && side < 2147483648.0)) {
      throw DatasetError(file, 0, "resolution must be positive and below 2^31");
    }
  }
  calibration.width = static_cast<int>(resolution[0]);
  calibration.height = static_cast<int>(resolution[1]);
  const std::vector<double> intrinsics = yaml.numbers("intrinsics", 4);
  calibration.fx = intrinsics[0];
  calibration.fy = intrinsics[1];
  calibration.cx = intrinsics[2];
  calibration.cy = intrinsics[3];
  if (yaml.has("distortion_coefficients")) {
    calibration.distortion = yaml.numbers("distortion_coefficients");
  }
  if (yaml.has("rate_hz")) calibration.rate_hz = yaml.number("rate_hz");
  calibration.T_BS = read_T_BS(yaml);
  return calibration;
}

ImuCalibration read_imu_yaml(const std::filesystem::path& file) {
  const detail::SensorYaml yaml(file);
  ImuCalibration calibration;
  calibration.rate_hz = yaml.number("rate_hz");
  calibration.gyroscope_noise_density = yaml.number("gyroscope_noise_density");
  calibration.gyroscope_random_walk = yaml.number("gyroscope_random_walk");
  calibration.accelerometer_noise_density = yaml.number("accelerometer_noise_density");
  calibration.accelerometer_random_walk = yaml.number("accelerometer_random_walk");
  calibration.T_BS = read_T_BS(yaml);
  return calibration;
}

}  // namespace orbgpu::io
