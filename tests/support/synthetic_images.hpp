#pragma once
// Reproducible synthetic test images: textured noise with blocks, and rectified stereo pairs
// made from it.
#include <algorithm>
#include <utility>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace orbgpu::test {

// A textured random image (blurred noise plus blocks), reproducible from the seed.
inline cv::Mat textured_image(int w, int h, int seed) {
  cv::Mat m(h, w, CV_8UC1);
  cv::RNG rng(seed);
  rng.fill(m, cv::RNG::UNIFORM, 0, 256);
  cv::Mat out;
  cv::GaussianBlur(m, out, cv::Size(3, 3), 0.5 + (seed % 5) * 0.3);
  const int blocks = 5 + seed % 20;
  for (int b = 0; b < blocks; ++b) {
    const int x = rng.uniform(0, w), y = rng.uniform(0, h);
    cv::rectangle(out, cv::Rect(x, y, rng.uniform(3, 60), rng.uniform(3, 60)),
                  cv::Scalar(rng.uniform(0, 256)), cv::FILLED);
  }
  return out;
}

// A rectified pair: the right image is the left one shifted left by a few pixels per band of
// rows (positive disparities), plus a little noise.
inline std::pair<cv::Mat, cv::Mat> shifted_pair(int w, int h, int seed) {
  const cv::Mat left = textured_image(w, h, seed);
  cv::Mat right(h, w, CV_8UC1);
  cv::RNG rng(seed + 1000);
  const int bands = 1 + seed % 6;
  for (int y = 0; y < h; ++y) {
    const int shift = 2 + (y * bands / h) * 3 + seed % 4;
    for (int x = 0; x < w; ++x) right.at<std::uint8_t>(y, x) = left.at<std::uint8_t>(y, std::min(w - 1, x + shift));
  }
  cv::Mat noise(h, w, CV_8SC1);
  rng.fill(noise, cv::RNG::UNIFORM, -2, 3);
  cv::Mat noisy;
  cv::add(right, noise, noisy, cv::noArray(), CV_8U);
  return {left, noisy};
}

}  // namespace orbgpu::test
