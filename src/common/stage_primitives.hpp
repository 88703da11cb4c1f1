#pragma once
// The image primitives the host pipeline is built from. The Reference backend implements them
// with the OpenCV calls ORB-SLAM3 makes; the Portable backend with orbgpu's shared arithmetic.
#include <vector>

#include <opencv2/core.hpp>

#include "orbgpu/arith/octree.hpp"
#include "orbgpu/arith/sincos.hpp"

namespace orbgpu {

class StagePrimitives {
 public:
  virtual ~StagePrimitives() = default;
  // Fills the 19-pixel frame of `padded` around `interior` (a view into it) by reflect-101.
  // `source` is what the interior was copied from: for level 0 a frame that is a sub-view of a
  // larger image takes that image's real neighbouring pixels (copyMakeBorder without
  // BORDER_ISOLATED); upper levels pass isolated = true.
  virtual void make_border(const cv::Mat& source, cv::Mat& padded, bool isolated) const = 0;
  // Bilinear downscale (cv::resize INTER_LINEAR) of src into dst, whose size is preset.
  virtual void downscale(const cv::Mat& src, cv::Mat& dst) const = 0;
  // cv::FAST with non-maximum suppression on a window; window-local candidates in emission order.
  virtual void fast(const cv::Mat& window, int threshold,
                    std::vector<arith::Candidate>& out) const = 0;
  virtual float fast_atan2(float y, float x) const = 0;
  // GaussianBlur 7x7, sigma 2, BORDER_REFLECT_101 of a standalone image.
  virtual void gaussian_blur(const cv::Mat& src, cv::Mat& dst) const = 0;
  virtual arith::SinCos sincos(float radians) const = 0;
};

}  // namespace orbgpu
