#pragma once
// Stereo extraction one frame ahead of tracking. With the Cuda backend a submitted pair is
// queued on the GPU (CudaExtractor::submit_stereo) and collected by take(), so the GPU extracts
// frame t+1 while frame t is tracked; the host backends extract in take(). Either way take()
// returns exactly what Extractor::extract_stereo would: only when the work runs changes.
//
// Stage times: the host backends extract the right image, then the left one (as
// Extractor::extract_stereo does, each on its own Extractor so both pyramids stay for the
// matcher), then match, each timed on its own. The Cuda backend runs the whole pair as one
// device submission, so only the pair's total is known (the parts are left unset).
#include <memory>
#include <optional>

#include <opencv2/core.hpp>

#include "orbgpu/extractor.hpp"

namespace orbgpu::tools {

class FeaturePipeline {
 public:
  // Throws what the extractor's constructor throws (e.g. Cuda without a device).
  FeaturePipeline(const ExtractorConfig& config, Backend backend);
  ~FeaturePipeline();

  const ScaleTables& scales() const { return scales_; }
  bool pipelined() const;
  void set_calibration(const StereoCalibration& calibration) { calibration_ = calibration; }
  // At most one pair is outstanding (std::logic_error otherwise).
  void submit(const cv::Mat& left, const cv::Mat& right);
  bool pending() const { return pending_; }
  struct Times {
    double total_ms = 0;  // in take() and submit(): extraction of both images and stereo matching
    std::optional<double> left_ms, right_ms, stereo_matching_ms;  // host backends only
  };
  // The features of the submitted pair; `times` receives the time spent here and in submit().
  StereoFeatures take(Times& times);

 private:
  std::unique_ptr<Extractor> host_left_, host_right_;
  StereoMatcher matcher_ = StereoMatcher::Portable;
  struct CudaSide;  // the CudaExtractor in builds with CUDA
  std::unique_ptr<CudaSide> cuda_;
  ScaleTables scales_;
  StereoCalibration calibration_;
  cv::Mat left_, right_;  // kept until taken (host backends extract then)
  bool pending_ = false;
  double submit_ms_ = 0;
};

}  // namespace orbgpu::tools
