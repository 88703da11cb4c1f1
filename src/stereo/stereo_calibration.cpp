#include <cmath>
#include <stdexcept>
#include <string>

#include <opencv2/core.hpp>

#include "../common/text_io.hpp"
#include "orbgpu/stereo.hpp"

namespace orbgpu {
namespace {

// The value of a numeric key, or NaN when the key is absent.
float number(const cv::FileStorage& fs, const char* key, const std::string& path) {
  const cv::FileNode n = fs[key];
  if (n.empty()) return std::nanf("");
  if (!n.isInt() && !n.isReal()) throw std::invalid_argument(path + ": " + key + " must be a number");
  return static_cast<float>(n.real());
}

}  // namespace

void StereoCalibration::validate() const {
  auto check = [](float v, const char* name) {
    if (!std::isfinite(v) || !(v > 0.0f))
      throw std::invalid_argument(std::string("orbgpu: stereo calibration: ") + name +
                                  " must be finite and positive, got " + std::to_string(v));
  };
  check(fx, "fx");
  check(bf, "bf");
}

StereoCalibration load_orbslam3_stereo_calibration(const std::string& path) {
  const cv::FileStorage fs = detail::open_orbslam3_settings(path);
  StereoCalibration c;
  const float old_fx = number(fs, "Camera.fx", path), old_bf = number(fs, "Camera.bf", path);
  const float new_fx = number(fs, "Camera1.fx", path), baseline = number(fs, "Stereo.b", path);
  if (!std::isnan(old_fx) && !std::isnan(old_bf)) {
    c = StereoCalibration{old_fx, old_bf};
  } else if (!std::isnan(new_fx) && !std::isnan(baseline)) {
    c = StereoCalibration{new_fx, new_fx * baseline};
  } else {
    throw std::runtime_error(path + ": no stereo calibration (Camera.fx and Camera.bf, or Camera1.fx and Stereo.b)");
  }
  try {
    c.validate();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(path + ": " + e.what());
  }
  return c;
}

}  // namespace orbgpu
