#include <stdexcept>
#include <string>

#include "orbgpu/stereo.hpp"
#include "stereo_inputs.hpp"

namespace orbgpu {

StereoMatches match_stereo(const Features& left, const Features& right,
                           const std::vector<cv::Mat>& left_levels,
                           const std::vector<cv::Mat>& right_levels, const ScaleTables& scales,
                           const StereoCalibration& calibration, StereoMatcher matcher) {
  const stereo::StereoInputs in =
      stereo::make_stereo_inputs(left, right, left_levels, right_levels, scales, calibration);
  StereoMatches out;
  // No left keypoints: ORB-SLAM3's Frame returns before matching, with empty arrays.
  if (in.left.empty()) return out;
  out.u_right.assign(in.left.size(), -1.0f);
  out.depth.assign(in.left.size(), -1.0f);
  if (matcher == StereoMatcher::Reference)
    stereo::match_reference(in, out);
  else
    stereo::match_portable(in, out);
  return out;
}

}  // namespace orbgpu
