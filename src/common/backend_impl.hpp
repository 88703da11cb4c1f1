#pragma once
// The interface every backend implements behind orbgpu::Extractor.
#include <vector>

#include <opencv2/core.hpp>

#include "orbgpu/extraction_times.hpp"
#include "orbgpu/features.hpp"
#include "orbgpu/stereo.hpp"

namespace orbgpu {

class BackendImpl {
 public:
  virtual ~BackendImpl() = default;
  // Inputs are already validated (non-empty CV_8UC1, at least kMinImageSide per side).
  virtual Features extract(const cv::Mat& gray, LappingArea lapping) = 0;
  // Both images of a pair; afterwards pyramid() shows the left one, stereo_pyramid() either.
  // With non-null `times` the backend sets the parts it can time (Extractor sets the total).
  virtual StereoFeatures extract_stereo(const cv::Mat& left, const cv::Mat& right,
                                        LappingArea left_lapping, LappingArea right_lapping,
                                        ExtractionTimes* times) = 0;
  // A rectified pair with lapping {0, 0} on both images, then stereo matching. Both images are
  // validated and of equal size, the calibration is valid.
  virtual StereoFeatures extract_stereo(const cv::Mat& left, const cv::Mat& right,
                                        const StereoCalibration& calibration,
                                        ExtractionTimes* times) = 0;
  virtual std::vector<cv::Mat> pyramid() const = 0;
  // Image 0 (left) or 1 (right) of the last stereo extraction.
  virtual std::vector<cv::Mat> stereo_pyramid(int image) const = 0;
};

}  // namespace orbgpu
