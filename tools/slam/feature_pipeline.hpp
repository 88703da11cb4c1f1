#pragma once
// Stereo extraction one frame ahead of tracking. With the Cuda backend a submitted pair is
// queued on the GPU (CudaExtractor::submit_stereo) and collected by take(), so the GPU extracts
// frame t+1 while frame t is tracked; the host backends extract in take(). Either way take()
// returns exactly what Extractor::extract_stereo would: only when the work runs changes.
//
// Stage times: the host backends' Extractor::extract_stereo reports the right extraction, the
// left one and stereo matching apart (orbgpu/extraction_times.hpp). The Cuda backend runs the
// whole pair as one device submission, so only the pair's total is known (the parts are unset).
#include <memory>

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
  // total_ms: the time spent in take() and submit() (extraction of both images and stereo
  // matching); the parts as the extractor reports them (host backends only).
  using Times = ExtractionTimes;
  // The features of the submitted pair and their times.
  StereoFeatures take(Times& times);

 private:
  std::unique_ptr<Extractor> host_;
  struct CudaSide;  // the CudaExtractor in builds with CUDA
  std::unique_ptr<CudaSide> cuda_;
  ScaleTables scales_;
  StereoCalibration calibration_;
  cv::Mat left_, right_;  // kept until taken (host backends extract then)
  bool pending_ = false;
  double submit_ms_ = 0;
};

}  // namespace orbgpu::tools
