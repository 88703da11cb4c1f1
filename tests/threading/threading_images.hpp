#pragma once
// Deterministic textured frames of several sizes for the threading tests.
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace orbgpu::test {

inline cv::Mat textured_frame(int width, int height, int seed) {
  cv::Mat image(height, width, CV_8UC1);
  cv::RNG rng(static_cast<std::uint64_t>(seed));
  rng.fill(image, cv::RNG::UNIFORM, 0, 256);
  cv::GaussianBlur(image, image, cv::Size(5, 5), 1.5);
  for (int i = 0; i < 60; ++i) {  // blocks with hard corners
    const cv::Point corner(rng.uniform(0, width), rng.uniform(0, height));
    const cv::Size size(rng.uniform(5, 60), rng.uniform(5, 60));
    cv::rectangle(image, cv::Rect(corner, size), cv::Scalar(rng.uniform(0, 256)), cv::FILLED);
  }
  return image;
}

// Different sizes on purpose: an extractor re-plans its buffers when the size changes, so
// threads that are at different frames exercise that concurrently too.
inline std::vector<cv::Mat> threading_frames() {
  return {textured_frame(640, 480, 1), textured_frame(752, 480, 2), textured_frame(320, 240, 3),
          textured_frame(67, 67, 4), textured_frame(1241, 376, 5)};
}

}  // namespace orbgpu::test
