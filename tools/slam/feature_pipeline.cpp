#include "feature_pipeline.hpp"

#include <chrono>
#include <stdexcept>
#include <utility>

#ifdef ORBGPU_WITH_CUDA
#include "orbgpu/cuda_extractor.hpp"
#endif

namespace orbgpu::tools {

#ifdef ORBGPU_WITH_CUDA
struct FeaturePipeline::CudaSide {
  CudaExtractor extractor;
};
#else
struct FeaturePipeline::CudaSide {};
#endif

namespace {
using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }
}  // namespace

FeaturePipeline::FeaturePipeline(const ExtractorConfig& config, Backend backend) {
#ifdef ORBGPU_WITH_CUDA
  if (backend == Backend::Cuda) {
    cuda_ = std::make_unique<CudaSide>(CudaSide{CudaExtractor(config)});
    scales_ = cuda_->extractor.scales();
    return;
  }
#endif
  host_ = std::make_unique<Extractor>(config, backend);
  scales_ = host_->scales();
}

FeaturePipeline::~FeaturePipeline() = default;

bool FeaturePipeline::pipelined() const { return cuda_ != nullptr; }

void FeaturePipeline::submit(const cv::Mat& left, const cv::Mat& right) {
  if (pending_) throw std::logic_error("FeaturePipeline: a pair is already outstanding");
  const auto t0 = Clock::now();
  left_ = left;
  right_ = right;
#ifdef ORBGPU_WITH_CUDA
  if (cuda_) cuda_->extractor.submit_stereo(left_, right_, calibration_);
#endif
  pending_ = true;
  submit_ms_ = ms_since(t0);
}

StereoFeatures FeaturePipeline::take(Times& times) {
  if (!pending_) throw std::logic_error("FeaturePipeline: nothing submitted");
  const auto t0 = Clock::now();
  times = Times{};
  pending_ = false;  // taken, even when it turns out to be a bad pair
  const cv::Mat left = std::move(left_), right = std::move(right_);
  StereoFeatures out;
#ifdef ORBGPU_WITH_CUDA
  if (cuda_) out = cuda_->extractor.collect_stereo();
#endif
  if (host_) out = host_->extract_stereo(left, right, calibration_, times);
  times.total_ms = submit_ms_ + ms_since(t0);
  return out;
}

}  // namespace orbgpu::tools
