// The Cuda backend behind orbgpu::Extractor.
#include <cuda_runtime.h>

#include "../common/cuda_backend_factory.hpp"
#include "orbgpu/cuda_extractor.hpp"

namespace orbgpu {
namespace {

class CudaBackend final : public BackendImpl {
 public:
  explicit CudaBackend(const ExtractorConfig& config) : ex_(config) {}
  Features extract(const cv::Mat& gray, LappingArea lapping) override { return ex_.extract(gray, lapping); }
  StereoFeatures extract_stereo(const cv::Mat& left, const cv::Mat& right, LappingArea l,
                                LappingArea r) override {
    return ex_.extract_stereo(left, right, l, r);
  }
  StereoFeatures extract_stereo(const cv::Mat& left, const cv::Mat& right,
                                const StereoCalibration& calibration) override {
    return ex_.extract_stereo(left, right, calibration);
  }
  std::vector<cv::Mat> pyramid() const override { return ex_.pyramid(0); }
  std::vector<cv::Mat> stereo_pyramid(int image) const override { return ex_.pyramid(image); }

 private:
  CudaExtractor ex_;
};

}  // namespace

bool cuda_device_available() {
  int count = 0;
  return cudaGetDeviceCount(&count) == cudaSuccess && count > 0;
}

std::unique_ptr<BackendImpl> make_cuda_backend(const ExtractorConfig& config) {
  return std::make_unique<CudaBackend>(config);
}

}  // namespace orbgpu
