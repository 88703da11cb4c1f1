#pragma once
// ORB-SLAM3's extractor pipeline on the host, generic over the image primitives it calls.
#include <memory>
#include <vector>

#include "backend_impl.hpp"
#include "exclusive_use.hpp"
#include "host_stage_times.hpp"
#include "orbgpu/extractor_config.hpp"
#include "orbgpu/scale_tables.hpp"
#include "stage_primitives.hpp"

namespace orbgpu {

class HostPipeline final : public BackendImpl {
 public:
  HostPipeline(const ExtractorConfig& config, std::unique_ptr<StagePrimitives> primitives,
               StereoMatcher matcher);

  Features extract(const cv::Mat& gray, LappingArea lapping) override;
  StereoFeatures extract_stereo(const cv::Mat& left, const cv::Mat& right,
                                LappingArea left_lapping, LappingArea right_lapping,
                                ExtractionTimes* times) override;
  StereoFeatures extract_stereo(const cv::Mat& left, const cv::Mat& right,
                                const StereoCalibration& calibration,
                                ExtractionTimes* times) override;
  std::vector<cv::Mat> pyramid() const override;
  std::vector<cv::Mat> stereo_pyramid(int image) const override;
  // The calls above throw std::logic_error while another thread is inside one of them
  // (docs/threading.md). Stage times of later extractions are added to *times (null: not timed).
  void time_stages(HostStageTimes* times) { times_ = times; }

 private:
  Features extract_one(const cv::Mat& gray, LappingArea lapping);
  StereoFeatures extract_pair(const cv::Mat& left, const cv::Mat& right, LappingArea left_lapping,
                              LappingArea right_lapping, ExtractionTimes* times);
  void build_pyramid(const cv::Mat& image);
  std::vector<cv::KeyPoint> detect_and_distribute(int level) const;
  void compute_descriptors(int level, const std::vector<cv::KeyPoint>& keypoints,
                           cv::Mat& descriptors) const;

  ExtractorConfig config_;
  ScaleTables scales_;
  std::unique_ptr<StagePrimitives> prim_;
  std::vector<cv::Mat> padded_;  // (w + 38) x (h + 38) per level
  std::vector<cv::Mat> levels_;  // interior views of padded_
  // The right image's pyramid of the last stereo pair (swapped with padded_/levels_, no copy).
  std::vector<cv::Mat> right_padded_, right_levels_;
  StereoMatcher matcher_;
  HostStageTimes* times_ = nullptr;
  ExclusiveUse in_use_{"orbgpu::Extractor"};
};

}  // namespace orbgpu
