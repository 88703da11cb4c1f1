#pragma once
// The interface every backend implements behind orbgpu::Extractor.
#include <vector>

#include <opencv2/core.hpp>

#include "orbgpu/features.hpp"

namespace orbgpu {

class BackendImpl {
 public:
  virtual ~BackendImpl() = default;
  // Inputs are already validated (non-empty CV_8UC1, at least kMinImageSide per side).
  virtual Features extract(const cv::Mat& gray, LappingArea lapping) = 0;
  virtual StereoFeatures extract_stereo(const cv::Mat& left, const cv::Mat& right,
                                        LappingArea left_lapping, LappingArea right_lapping) {
    StereoFeatures out;
    out.right = extract(right, right_lapping);
    out.left = extract(left, left_lapping);  // last, so pyramid() shows the left image
    return out;
  }
  virtual std::vector<cv::Mat> pyramid() const = 0;
};

}  // namespace orbgpu
