#include "orbgpu/extractor_config.hpp"

#include <climits>
#include <cmath>
#include <stdexcept>
#include <string>

#include <opencv2/core.hpp>

#include "text_io.hpp"

namespace orbgpu {
namespace {

void require(bool ok, const std::string& message) {
  if (!ok) throw std::invalid_argument("orbgpu::ExtractorConfig: " + message);
}

}  // namespace

void ExtractorConfig::validate() const {
  require(nfeatures >= 1 && nfeatures <= 1000000,
          "nfeatures must be in [1, 1000000], got " + std::to_string(nfeatures));
  require(std::isfinite(scale_factor) && scale_factor > 1.f && scale_factor <= 16.f,
          "scale_factor must be in (1, 16], got " + std::to_string(scale_factor));
  require(nlevels >= 1 && nlevels <= 32,
          "nlevels must be in [1, 32], got " + std::to_string(nlevels));
  // The top level's scale, iterated in float as ScaleTables computes it. Past the largest image
  // side every level is smaller than a pixel, and ORB-SLAM3's patch size int(31 * scale) would
  // overflow (undefined behaviour) before float does.
  float top_scale = 1.f;
  for (int l = 1; l < nlevels; ++l)
    top_scale = static_cast<float>(static_cast<double>(top_scale) * scale_factor);
  require(top_scale <= kMaxLevelScale,
          "scale_factor^(nlevels - 1) must be at most " + std::to_string(kMaxLevelScale) +
              " (the largest image side), got " + std::to_string(top_scale));
  require(ini_th_fast >= 0 && ini_th_fast <= 255,
          "ini_th_fast must be in [0, 255], got " + std::to_string(ini_th_fast));
  require(min_th_fast >= 0 && min_th_fast <= 255,
          "min_th_fast must be in [0, 255], got " + std::to_string(min_th_fast));
}

ExtractorConfig load_orbslam3_settings(const std::string& path, ExtractorConfig defaults) {
  const cv::FileStorage fs = detail::open_orbslam3_settings(path);
  ExtractorConfig c = defaults;
  auto read_int = [&](const char* key, int& out) {
    const cv::FileNode n = fs[key];
    if (n.empty()) return;
    if (!n.isInt() && !n.isReal())
      throw std::invalid_argument(path + ": " + key + " must be a number");
    const double value = n.real();
    // Converting a double outside int's range (or NaN) to int is undefined behaviour.
    if (!(value > static_cast<double>(INT_MIN) - 1.0 && value < static_cast<double>(INT_MAX) + 1.0))
      throw std::invalid_argument(path + ": " + key + " is out of range: " + std::to_string(value));
    out = static_cast<int>(value);
  };
  read_int("ORBextractor.nFeatures", c.nfeatures);
  read_int("ORBextractor.nLevels", c.nlevels);
  read_int("ORBextractor.iniThFAST", c.ini_th_fast);
  read_int("ORBextractor.minThFAST", c.min_th_fast);
  const cv::FileNode sf = fs["ORBextractor.scaleFactor"];
  if (!sf.empty()) {
    if (!sf.isInt() && !sf.isReal())
      throw std::invalid_argument(path + ": ORBextractor.scaleFactor must be a number");
    c.scale_factor = static_cast<float>(sf.real());
  }
  c.validate();
  return c;
}

}  // namespace orbgpu
