#pragma once
// What an extraction returns, in ORB-SLAM3's output order.
#include <vector>

#include <opencv2/core.hpp>

namespace orbgpu {

// Keypoints with lap_begin <= x <= lap_end (level-0 pixels, inclusive) are ORB-SLAM3's
// "lapping area" (the overlap of fisheye stereo): they are moved to the end of the output, in
// reverse order. Callers of ORB-SLAM3 pass {0, 0} for pinhole stereo, {0, 1000} for monocular
// frames and the overlap range for fisheye stereo. The default means "no lapping area".
struct LappingArea {
  int begin = 0;
  int end = -1;

  static constexpr LappingArea none() { return {0, -1}; }
  static constexpr LappingArea monocular() { return {0, 1000}; }
};

struct Features {
  std::vector<cv::KeyPoint> keypoints;  // octave = pyramid level, pt in level-0 pixels
  cv::Mat descriptors;                  // keypoints.size() x 32, CV_8U; row i is keypoint i's
  int mono_count = 0;                   // keypoints outside the lapping area come first
};

// Stereo matches, one entry per left keypoint (include/orbgpu/stereo.hpp): the sub-pixel column
// of the match in the right image (level-0 pixels) and the depth bf / disparity; both exactly
// -1.0f when the keypoint has no match.
struct StereoMatches {
  std::vector<float> u_right;
  std::vector<float> depth;
};

struct StereoFeatures {
  Features left, right;
  StereoMatches matches;  // filled by extract_stereo with a StereoCalibration, else empty
};

}  // namespace orbgpu
