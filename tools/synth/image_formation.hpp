#pragma once
// Camera effects applied to rendered radiance: exposure gain, motion blur, defocus,
// Gaussian sensor noise and 8-bit quantisation.
#include <Eigen/Core>
#include <opencv2/core/mat.hpp>

namespace orbgpu::synth {

class Random;

struct SensorEffects {
  double gain = 1.0;
  /// Image-space displacement of the scene during the exposure (pixels); blurs along it.
  Eigen::Vector2d motion_streak_px = Eigen::Vector2d::Zero();
  double defocus_sigma_px = 0.0;  ///< Gaussian blur; 0 disables
  double noise_sigma = 0.0;       ///< grey levels
};

/// Returns the CV_8UC1 image; `noise` supplies the sensor noise (row-major order).
cv::Mat form_image(const cv::Mat& radiance, const SensorEffects& effects, Random& noise);

/// Normalised line kernel of the given displacement, sampled with sub-pixel weights.
cv::Mat motion_blur_kernel(const Eigen::Vector2d& streak_px);

}  // namespace orbgpu::synth
