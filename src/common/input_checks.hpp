#pragma once
// Validation of images handed to an extractor, shared by every backend.
#include <opencv2/core.hpp>

#include "orbgpu/stereo.hpp"

namespace orbgpu {

// 16-pixel detection border on both sides plus one 35-pixel cell.
inline constexpr int kMinImageSide = 2 * 16 + 35;
inline constexpr int kMaxImageSide = 1 << 15;

// Throws std::invalid_argument with a message naming `what` and the problem.
void check_input_image(const cv::Mat& image, const char* what);
// Both images checked as above, of equal size (a rectified pair), and a valid calibration.
void check_stereo_input(const cv::Mat& left, const cv::Mat& right,
                        const StereoCalibration& calibration);

}  // namespace orbgpu
