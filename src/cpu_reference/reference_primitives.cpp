#include "reference_primitives.hpp"

#include <cmath>

#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>

#include "orbgpu/arith/cell_grid.hpp"

namespace orbgpu {
namespace {

constexpr int kPad = arith::kEdgeThreshold;

class ReferencePrimitives final : public StagePrimitives {
 public:
  void make_border(const cv::Mat& source, cv::Mat& padded, bool isolated) const override {
    // As ORB-SLAM3: level 0 from the caller's image (its ROI parent supplies real neighbours),
    // upper levels in place from the interior with BORDER_ISOLATED.
    const int type = cv::BORDER_REFLECT_101 | (isolated ? cv::BORDER_ISOLATED : 0);
    cv::copyMakeBorder(source, padded, kPad, kPad, kPad, kPad, type);
  }

  void downscale(const cv::Mat& src, cv::Mat& dst) const override {
    cv::resize(src, dst, dst.size(), 0, 0, cv::INTER_LINEAR);
  }

  void fast(const cv::Mat& window, int threshold,
            std::vector<arith::Candidate>& out) const override {
    std::vector<cv::KeyPoint> kps;
    cv::FAST(window, kps, threshold, true);
    out.clear();
    out.reserve(kps.size());
    for (const cv::KeyPoint& k : kps) out.push_back({k.pt.x, k.pt.y, k.response});
  }

  float fast_atan2(float y, float x) const override { return cv::fastAtan2(y, x); }

  void gaussian_blur(const cv::Mat& src, cv::Mat& dst) const override {
    cv::GaussianBlur(src, dst, cv::Size(7, 7), 2, 2, cv::BORDER_REFLECT_101);
  }

  arith::SinCos sincos(float radians) const override {
    return {std::sin(radians), std::cos(radians)};  // glibc sinf / cosf
  }
};

}  // namespace

std::unique_ptr<StagePrimitives> make_reference_primitives() {
  return std::make_unique<ReferencePrimitives>();
}

}  // namespace orbgpu
