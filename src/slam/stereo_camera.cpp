#include "orbgpu/slam/stereo_camera.hpp"

#include <cmath>
#include <stdexcept>

namespace orbgpu::slam {

void StereoCamera::validate() const {
  const auto positive = [](double v) { return std::isfinite(v) && v > 0; };
  if (!positive(fx) || !positive(fy)) throw std::invalid_argument("stereo camera: focal lengths must be positive");
  if (!std::isfinite(cx) || !std::isfinite(cy)) throw std::invalid_argument("stereo camera: principal point is not finite");
  if (!positive(bf)) throw std::invalid_argument("stereo camera: bf (baseline times fx) must be positive");
  if (width <= 0 || height <= 0) throw std::invalid_argument("stereo camera: image size must be positive");
}

}  // namespace orbgpu::slam
