#include "synth/image_formation.hpp"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "synth/random.hpp"

namespace orbgpu::synth {

cv::Mat motion_blur_kernel(const Eigen::Vector2d& streak_px) {
  const double length = streak_px.norm();
  const int half = static_cast<int>(std::ceil(std::max(std::abs(streak_px.x()),
                                                       std::abs(streak_px.y())) / 2.0)) + 1;
  const int size = 2 * half + 1;
  cv::Mat kernel(size, size, CV_32F, cv::Scalar(0));
  const int samples = std::max(2, static_cast<int>(std::ceil(length * 4)));
  for (int i = 0; i < samples; ++i) {
    const double s = (i + 0.5) / samples - 0.5;
    const double x = half + s * streak_px.x(), y = half + s * streak_px.y();
    const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
    const float wx = static_cast<float>(x - x0), wy = static_cast<float>(y - y0);
    kernel.at<float>(y0, x0) += (1 - wx) * (1 - wy);
    kernel.at<float>(y0, x0 + 1) += wx * (1 - wy);
    kernel.at<float>(y0 + 1, x0) += (1 - wx) * wy;
    kernel.at<float>(y0 + 1, x0 + 1) += wx * wy;
  }
  return kernel / cv::sum(kernel)[0];
}

cv::Mat form_image(const cv::Mat& radiance, const SensorEffects& effects, Random& noise) {
  cv::Mat signal = radiance;
  if (effects.motion_streak_px.norm() >= 0.5) {
    cv::Mat blurred;
    cv::filter2D(signal, blurred, CV_32F, motion_blur_kernel(effects.motion_streak_px),
                 cv::Point(-1, -1), 0, cv::BORDER_REFLECT);
    signal = blurred;
  }
  if (effects.defocus_sigma_px > 0) {
    cv::Mat blurred;
    cv::GaussianBlur(signal, blurred, cv::Size(0, 0), effects.defocus_sigma_px, 0,
                     cv::BORDER_REFLECT);
    signal = blurred;
  }
  cv::Mat image(signal.rows, signal.cols, CV_8UC1);
  const bool noisy = effects.noise_sigma > 0;
  for (int row = 0; row < signal.rows; ++row) {
    const float* in = signal.ptr<float>(row);
    std::uint8_t* out = image.ptr<std::uint8_t>(row);
    for (int col = 0; col < signal.cols; ++col) {
      double value = effects.gain * in[col];
      if (noisy) value += effects.noise_sigma * noise.gaussian();
      out[col] = static_cast<std::uint8_t>(std::clamp(value, 0.0, 255.0) + 0.5);  // round
    }
  }
  return image;
}

}  // namespace orbgpu::synth
