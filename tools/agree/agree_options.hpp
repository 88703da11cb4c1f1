#pragma once
// The command line of orbgpu-agree.
#include <optional>
#include <string>

#include <opencv2/core.hpp>

#include "orbgpu/extractor.hpp"
#include "orbgpu/stereo.hpp"

namespace orbgpu::agree {

enum class CameraChoice { Left, Right, Both };
std::string to_string(CameraChoice camera);

struct FrameSelection {
  int start = 0;    // index of the first frame (stereo pair for --camera both)
  int count = -1;   // -1: up to the end
  int stride = 1;
};

struct AgreeOptions {
  std::string input;  // EuRoC/ASL sequence, image folder, image or video file
  CameraChoice camera = CameraChoice::Left;
  bool camera_given = false;
  FrameSelection selection;

  Backend candidate = Backend::Portable;
  Backend reference = Backend::Reference;  // unused when against_dir is set
  std::string against_dir;                 // the reference side is a folder of dumps

  ExtractorConfig config;  // validated
  LappingArea lapping = LappingArea::none();
  std::string settings_path;                 // empty if not given
  std::optional<cv::Size> settings_image_size;  // Camera.width/height of --settings

  // Stereo matching of --camera both pairs (stereo_setup.hpp picks the calibration).
  std::optional<StereoCalibration> stereo_flags;  // --fx/--bf, validated
  bool no_stereo_matches = false;                 // --no-stereo-matches

  std::string json_path;
  std::string out_dir;
  std::optional<double> require_percent;
  int max_mismatches = 20;
  bool quiet = false;
};

// Parses and validates argv. Returns nothing when --help was asked for (the help text is
// printed to stdout); throws ToolError for anything invalid.
std::optional<AgreeOptions> parse_agree_options(int argc, char** argv);

}  // namespace orbgpu::agree
