#include "portable_primitives.hpp"

#include <vector>

#include "orbgpu/arith/border.hpp"
#include "orbgpu/arith/cell_grid.hpp"
#include "orbgpu/arith/fast.hpp"
#include "orbgpu/arith/gaussian.hpp"
#include "orbgpu/arith/orientation.hpp"
#include "orbgpu/arith/resize.hpp"
#include "orbgpu/arith/sincos.hpp"
#include "portable_stages.hpp"

namespace orbgpu {
namespace {

class PortablePrimitives final : public StagePrimitives {
 public:
  void make_border(const cv::Mat& source, cv::Mat& padded, bool isolated) const override {
    portable::make_border(source, padded, arith::kEdgeThreshold, isolated);
  }
  void downscale(const cv::Mat& src, cv::Mat& dst) const override {
    portable::downscale(src, dst);
  }
  void fast(const cv::Mat& window, int threshold,
            std::vector<arith::Candidate>& out) const override {
    portable::fast_window(window, threshold, out);
  }
  float fast_atan2(float y, float x) const override { return arith::fast_atan2_deg(y, x); }
  void gaussian_blur(const cv::Mat& src, cv::Mat& dst) const override {
    portable::gaussian_blur(src, dst);
  }
  arith::SinCos sincos(float radians) const override { return arith::glibc_sincosf(radians); }
};

}  // namespace

std::unique_ptr<StagePrimitives> make_portable_primitives() {
  return std::make_unique<PortablePrimitives>();
}

}  // namespace orbgpu
