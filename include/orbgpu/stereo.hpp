#pragma once
// ORB-SLAM3's rectified-stereo matching (Frame::ComputeStereoMatches of v1.0), bit for bit:
// for every left keypoint the sub-pixel column of its match in the right image and its depth.
// The exact rules are in docs/algorithm.md, part S (stereo matching).
//
//   orbgpu::Extractor ex(config, orbgpu::Backend::Cuda);
//   orbgpu::StereoFeatures s = ex.extract_stereo(left, right, orbgpu::StereoCalibration{435.2f, 47.872f});
//   // s.matches.u_right[i], s.matches.depth[i]: -1 where left keypoint i has no match
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "orbgpu/features.hpp"
#include "orbgpu/scale_tables.hpp"

namespace orbgpu {

// The rectified pair's calibration: fx of the rectified left camera (pixels) and bf, the
// baseline in metres times fx (ORB-SLAM3's Camera.fx and Camera.bf, mbf).
struct StereoCalibration {
  float fx = 0.0f;
  float bf = 0.0f;

  // Throws std::invalid_argument unless both are finite and positive.
  void validate() const;
};

// Reads the rectified calibration from an ORB-SLAM3 settings file (YAML, as cv::FileStorage reads
// it): Camera.fx and Camera.bf (the format before v1.0), or Camera1.fx and Stereo.b (v1.0's,
// bf = fx * b in float). Throws std::runtime_error when the file cannot be read or has neither,
// std::invalid_argument for values that are not finite and positive.
StereoCalibration load_orbslam3_stereo_calibration(const std::string& path);

// Host implementations of the matcher. Both give the same bits; the Cuda backend matches on the
// device inside Extractor::extract_stereo.
enum class StereoMatcher {
  Reference,  // ORB-SLAM3's own formulation: row lists, OpenCV's L1 norm, a sort for the median
  Portable,   // the per-keypoint formulation the CUDA kernel runs (orbgpu's shared arithmetic)
};

// Matches left keypoints to right keypoints of a rectified pair extracted with lapping {0, 0}.
// `left_levels` / `right_levels` are the two pyramids (Extractor::pyramid(), ORB-SLAM3's
// mvImagePyramid: level l unpadded, same size in both). Returns one entry per left keypoint
// (empty vectors when there are none). Throws std::invalid_argument for unequal image sizes, a
// bad calibration, pyramids that do not match `scales`, or keypoints outside the images.
StereoMatches match_stereo(const Features& left, const Features& right,
                           const std::vector<cv::Mat>& left_levels,
                           const std::vector<cv::Mat>& right_levels, const ScaleTables& scales,
                           const StereoCalibration& calibration,
                           StereoMatcher matcher = StereoMatcher::Portable);

}  // namespace orbgpu
