#pragma once
// The stereo-match dump format (tests/data/golden-stereo.tar.xz): a header line
// "# nLeft=<N> nRight=<Nr> matched=<k> w=<cols> h=<rows> fx=<fx> bf=<bf>" then one tab-separated
// line per left keypoint "index uRight depth", every float printed with %.9g (exact round trip),
// "-1 -1" when unmatched; k counts the lines whose uRight is not -1.
#include <iosfwd>
#include <string>

#include <opencv2/core.hpp>

#include "orbgpu/features.hpp"
#include "orbgpu/stereo.hpp"

namespace orbgpu {

std::string format_stereo_dump(const StereoFeatures& pair, cv::Size image_size,
                               const StereoCalibration& calibration);
void write_stereo_dump(const std::string& path, const StereoFeatures& pair, cv::Size image_size,
                       const StereoCalibration& calibration);

struct StereoDump {
  int left_count = 0, right_count = 0, matched = 0;
  cv::Size image_size;
  StereoCalibration calibration;
  StereoMatches matches;
};
// Throws std::runtime_error naming the file and line for malformed input.
StereoDump parse_stereo_dump(std::istream& in, const std::string& name);
StereoDump read_stereo_dump(const std::string& path);

}  // namespace orbgpu
