#pragma once
// The command line of orbgpu-extract.
#include <optional>
#include <string>
#include <vector>

#include "orbgpu/extractor.hpp"

namespace orbgpu::tools {

struct ExtractOptions {
  std::string input;     // an image, or a folder of images (empty with --stereo)
  std::vector<std::string> stereo;  // --stereo LEFT RIGHT: a rectified pair, with matching
  StereoCalibration calibration;    // --fx/--bf, or Camera.* of --settings (stereo only)
  std::string dump;      // --dump FILE (single image), empty if not given
  std::string dump_dir;  // --dump-dir DIR (one <stem>.tsv per image), empty if not given
  Backend backend = Backend::Reference;
  ExtractorConfig config;  // validated
  LappingArea lapping = LappingArea::none();
  bool quiet = false;
};

// Parses and validates argv. Returns nothing when --help was asked for (the help text is
// printed to stdout); throws ToolError for anything invalid.
std::optional<ExtractOptions> parse_extract_options(int argc, char** argv);

}  // namespace orbgpu::tools
