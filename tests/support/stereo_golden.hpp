#pragma once
// The golden stereo-matching outputs of the real ORB-SLAM3 (tests/data/golden-stereo.tar.xz,
// unpacked by CMake): each with its input pair, calibration and extractor settings.
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "orbgpu/extractor_config.hpp"
#include "orbgpu/stereo.hpp"

namespace orbgpu::test {

struct StereoGolden {
  std::string name;             // <name>.tsv
  std::string left, right;      // image stems: opencv-doc (aloeL) or golden-stereo/inputs
  bool opencv_doc;              // where the images are
  const char* fx;               // as the goldens' README gives them, parsed with strtof
  const char* bf;
  ExtractorConfig config;
  std::string dumps;            // <dumps>.L.tsv / <dumps>.R.tsv: the extractor outputs

  StereoCalibration calibration() const;
};

const std::vector<StereoGolden>& stereo_goldens();
std::string stereo_golden_path(const std::string& file);  // file inside the unpacked folder
// Loads one image of a golden pair (empty Mat when it cannot be found or decoded here).
cv::Mat load_stereo_image(const StereoGolden& g, bool right);

}  // namespace orbgpu::test
