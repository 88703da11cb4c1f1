// The stereo calibration (fx, bf) of an EuRoC/ASL sequence from its cam0/cam1 sensor.yaml.
#include <array>
#include <cmath>
#include <stdexcept>

#include "orbgpu/io/euroc.hpp"
#include "stereo_setup.hpp"

namespace orbgpu::agree {
namespace {

using Transform = std::array<double, 16>;  // row-major 4x4, [R t; 0 1]

// The position of b's origin in a's frame: R_a^T (t_b - t_a), for body <- sensor transforms a and b.
std::array<double, 3> relative_translation(const Transform& a, const Transform& b) {
  const double d[3] = {b[3] - a[3], b[7] - a[7], b[11] - a[11]};
  std::array<double, 3> t{};
  for (int i = 0; i < 3; ++i) t[i] = a[0 * 4 + i] * d[0] + a[1 * 4 + i] * d[1] + a[2 * 4 + i] * d[2];
  return t;
}

}  // namespace

std::optional<StereoCalibration> euroc_stereo_calibration(const std::string& root, std::string& problem) {
  try {
    const io::EurocSequence sequence(root);
    const std::optional<io::CameraCalibration> cam0 = sequence.camera_calibration(0);
    const std::optional<io::CameraCalibration> cam1 = sequence.camera_calibration(1);
    if (!cam0 || !cam1) {
      problem = std::string("'") + root + "' has no mav0/" + (cam0 ? "cam1" : "cam0") + "/sensor.yaml";
      return std::nullopt;
    }
    const std::array<double, 3> t = relative_translation(cam0->T_BS, cam1->T_BS);
    const double baseline = std::sqrt(t[0] * t[0] + t[1] * t[1] + t[2] * t[2]);
    const StereoCalibration calibration{static_cast<float>(cam0->fx), static_cast<float>(cam0->fx * baseline)};
    try {
      calibration.validate();
    } catch (const std::invalid_argument&) {
      problem = "the sensor.yaml files of '" + root + "' give fx = " + std::to_string(cam0->fx) +
                " and a baseline of " + std::to_string(baseline) + " m, not a stereo calibration";
      return std::nullopt;
    }
    return calibration;
  } catch (const io::DatasetError& e) {
    problem = e.what();
    return std::nullopt;
  }
}

}  // namespace orbgpu::agree
