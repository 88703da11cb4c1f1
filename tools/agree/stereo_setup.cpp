// Which calibration, if any, orbgpu-agree matches --camera both pairs with.
#include "stereo_setup.hpp"

#include <stdexcept>

#include "tool_error.hpp"

namespace orbgpu::agree {
namespace {

bool lapping_is_stereo(const LappingArea& lapping) {
  const bool none = lapping.end < lapping.begin;
  return none || (lapping.begin == 0 && lapping.end == 0);
}

// Settings without a calibration (a monocular file) give none; bad values are an error.
std::optional<StereoCalibration> settings_calibration(const std::string& path) {
  try {
    return load_orbslam3_stereo_calibration(path);
  } catch (const std::invalid_argument& e) {
    usage_error("--settings '" + path + "': " + e.what());
  } catch (const std::runtime_error&) {
    return std::nullopt;
  }
}

}  // namespace

StereoSetup resolve_stereo_setup(const AgreeOptions& options) {
  StereoSetup setup;
  if (options.camera != CameraChoice::Both || options.no_stereo_matches) return setup;
  if (!options.against_dir.empty()) {
    setup.not_compared = "the reference side is a folder of dumps, which hold no stereo matches";
    return setup;
  }
  if (!lapping_is_stereo(options.lapping)) {
    setup.not_compared = "extract_stereo matches pairs extracted with lapping {0, 0}, and --lapping is " +
                         std::to_string(options.lapping.begin) + " " + std::to_string(options.lapping.end);
    return setup;
  }
  if (options.stereo_flags) {
    setup.calibration = options.stereo_flags;
    setup.calibration_source = "--fx/--bf";
    return setup;
  }
  if (!options.settings_path.empty()) {
    if ((setup.calibration = settings_calibration(options.settings_path))) {
      setup.calibration_source = "--settings '" + options.settings_path + "'";
      return setup;
    }
  }
  std::string problem;
  if ((setup.calibration = euroc_stereo_calibration(options.input, problem))) {
    setup.calibration_source = "cam0/cam1 sensor.yaml of '" + options.input + "'";
    return setup;
  }
  setup.no_calibration = problem + (options.settings_path.empty() ? "" : ", and '" + options.settings_path +
                                                                             "' has no Camera.fx/Camera.bf");
  return setup;
}

}  // namespace orbgpu::agree
