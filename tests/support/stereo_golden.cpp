#include "support/stereo_golden.hpp"

#include <cstdlib>

#include "support/test_images.hpp"

namespace orbgpu::test {
namespace {

// ORBGPU_GOLDEN_STEREO_DIR from the environment (bundled test binaries), else the build's copy.
std::string golden_stereo_dir() {
  if (const char* env = std::getenv("ORBGPU_GOLDEN_STEREO_DIR")) return env;
  return ORBGPU_GOLDEN_STEREO_DIR;
}

const ExtractorConfig kEuroc{1200, 1.2f, 8, 20, 7};

}  // namespace

StereoCalibration StereoGolden::calibration() const {
  return StereoCalibration{std::strtof(fx, nullptr), std::strtof(bf, nullptr)};
}

const std::vector<StereoGolden>& stereo_goldens() {
  static const std::vector<StereoGolden> goldens = {
      {"aloe_full", "aloeL", "aloeR", true, "435.2", "47.872", kEuroc, "aloe_full"},
      {"aloe_full_fx60", "aloeL", "aloeR", true, "60", "6.6", kEuroc, "aloe_full"},
      {"aloe_full_fx30", "aloeL", "aloeR", true, "30", "3.3", kEuroc, "aloe_full"},
      {"aloe_752", "aloe752_L", "aloe752_R", false, "435.2", "47.872", kEuroc, "aloe_752"},
      {"aloe_752_kitti12", "aloe752_L", "aloe752_R", false, "435.2", "47.872",
       ExtractorConfig{2000, 1.2f, 8, 12, 7}, "aloe_752_kitti12"},
      {"aloe_crop752", "aloecrop752_L", "aloecrop752_R", false, "435.2", "47.872", kEuroc,
       "aloe_crop752"},
      {"aloe_752_swapflip", "aloe752sf_L", "aloe752sf_R", false, "435.2", "47.872", kEuroc,
       "aloe_752_swapflip"},
      {"aloe_752_noise", "aloe752_L", "aloe752noise_R", false, "435.2", "47.872", kEuroc,
       "aloe_752_noise"},
      {"aloe_kitti500", "aloekitti500_L", "aloekitti500_R", false, "718.856", "386.1448",
       ExtractorConfig{2000, 1.2f, 8, 20, 7}, "aloe_kitti500"},
      {"motorcycle", "motorcycle_L", "motorcycle_R", false, "994.978", "192.031749", kEuroc,
       "motorcycle"},
      {"chess01", "chess01_L", "chess01_R", false, "510.062", "56.10682", kEuroc, "chess01"},
      {"chess03_12", "chess03_L", "chess03_R", false, "510.062", "56.10682",
       ExtractorConfig{1500, 1.2f, 8, 12, 7}, "chess03_12"},
  };
  return goldens;
}

std::string stereo_golden_path(const std::string& file) { return golden_stereo_dir() + "/" + file; }

cv::Mat load_stereo_image(const StereoGolden& g, bool right) {
  const std::string& stem = right ? g.right : g.left;
  if (g.opencv_doc) return load_image(stem);
  // Bundled runs put PGM copies under ORBGPU_STEREO_INPUT_DIR; else the unpacked PNGs.
  const char* env = std::getenv("ORBGPU_STEREO_INPUT_DIR");
  return load_image_from(env ? env : stereo_golden_path("inputs"), stem);
}

}  // namespace orbgpu::test
