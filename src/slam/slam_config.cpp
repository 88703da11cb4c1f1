#include "orbgpu/slam/slam_config.hpp"

#include <stdexcept>

#include <opencv2/core.hpp>

namespace orbgpu::slam {

namespace {
bool read_number(const cv::FileStorage& fs, const char* key, double& out) {
  const cv::FileNode node = fs[key];
  if (node.empty() || !(node.isReal() || node.isInt())) return false;
  out = static_cast<double>(node);
  return true;
}
}  // namespace

SlamConfig load_slam_settings(const std::string& path, SlamConfig defaults) {
  cv::FileStorage fs;
  try {
    fs.open(path, cv::FileStorage::READ);
  } catch (const cv::Exception& e) {
    throw std::runtime_error("cannot parse settings file " + path + ": " + e.what());
  }
  if (!fs.isOpened()) throw std::runtime_error("cannot read settings file " + path);
  try {
    if (!read_number(fs, "Stereo.ThDepth", defaults.th_depth_baselines)) read_number(fs, "ThDepth", defaults.th_depth_baselines);
    if (!read_number(fs, "Camera.fps", defaults.fps)) read_number(fs, "Camera1.fps", defaults.fps);
  } catch (const cv::Exception& e) {  // e.g. a top level that is not a map
    throw std::runtime_error("cannot read settings file " + path + ": " + e.what());
  }
  if (!(defaults.th_depth_baselines > 0)) throw std::invalid_argument(path + ": ThDepth must be positive");
  if (!(defaults.fps > 0)) throw std::invalid_argument(path + ": Camera.fps must be positive");
  return defaults;
}

}  // namespace orbgpu::slam
