#pragma once
// Whole-image stages written on the shared arithmetic. Each is the host twin of a CUDA kernel
// and is tested bit-for-bit against its OpenCV counterpart.
#include <vector>

#include <opencv2/core.hpp>

#include "orbgpu/arith/octree.hpp"

namespace orbgpu::portable {

// cv::resize(src, dst, dst.size(), 0, 0, INTER_LINEAR) for 8-bit images with dst not larger.
void downscale(const cv::Mat& src, cv::Mat& dst);
// cv::copyMakeBorder(source, padded, b, b, b, b, BORDER_REFLECT_101 [| BORDER_ISOLATED]).
void make_border(const cv::Mat& source, cv::Mat& padded, int border, bool isolated);
// cv::FAST(window, kps, threshold, true) as candidates (x, y, response) in emission order.
void fast_window(const cv::Mat& window, int threshold, std::vector<arith::Candidate>& out);
// cv::GaussianBlur(src, dst, Size(7, 7), 2, 2, BORDER_REFLECT_101).
void gaussian_blur(const cv::Mat& src, cv::Mat& dst);

}  // namespace orbgpu::portable
