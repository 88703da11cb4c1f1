#pragma once
// Include in exactly one source of a test binary that links opencv_imgcodecs.
#include <opencv2/imgcodecs.hpp>

#include "support/test_images.hpp"

namespace orbgpu::test {
inline const bool kImgcodecsDecoderRegistered = [] {
  set_image_decoder([](const std::string& p) { return cv::imread(p, cv::IMREAD_GRAYSCALE); });
  return true;
}();
}  // namespace orbgpu::test
