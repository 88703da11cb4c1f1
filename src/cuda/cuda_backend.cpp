// The Cuda backend behind orbgpu::Extractor.
#include <cuda_runtime.h>

#include "../common/cuda_backend_factory.hpp"
#include "../common/exclusive_use.hpp"
#include "orbgpu/cuda_extractor.hpp"

namespace orbgpu {
namespace {

class CudaBackend final : public BackendImpl {
 public:
  explicit CudaBackend(const ExtractorConfig& config) : ex_(config) {}
  // The guard names the Extractor, as the host backends' does (docs/threading.md).
  Features extract(const cv::Mat& gray, LappingArea lapping) override {
    const ExclusiveUse::Scope hold(in_use_);
    return ex_.extract(gray, lapping);
  }
  // One device submission extracts both images (and matches them): the parts of `times` do
  // not exist apart and stay unset; Extractor times the whole call.
  StereoFeatures extract_stereo(const cv::Mat& left, const cv::Mat& right, LappingArea l,
                                LappingArea r, ExtractionTimes* /*times*/) override {
    const ExclusiveUse::Scope hold(in_use_);
    return ex_.extract_stereo(left, right, l, r);
  }
  StereoFeatures extract_stereo(const cv::Mat& left, const cv::Mat& right,
                                const StereoCalibration& calibration,
                                ExtractionTimes* /*times*/) override {
    const ExclusiveUse::Scope hold(in_use_);
    return ex_.extract_stereo(left, right, calibration);
  }
  std::vector<cv::Mat> pyramid() const override {
    const ExclusiveUse::Scope hold(in_use_);
    return ex_.pyramid(0);
  }
  std::vector<cv::Mat> stereo_pyramid(int image) const override {
    const ExclusiveUse::Scope hold(in_use_);
    return ex_.pyramid(image);
  }

 private:
  CudaExtractor ex_;
  ExclusiveUse in_use_{"orbgpu::Extractor"};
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
