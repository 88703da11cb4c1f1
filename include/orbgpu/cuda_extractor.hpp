#pragma once
// The Cuda backend's own interface: everything orbgpu::Extractor offers, plus asynchronous
// submission, device-memory input and the extractor's CUDA stream. No CUDA headers needed.
//
// Per frame (or stereo pair) the extractor makes one host-to-device copy (image bytes staged in
// pinned memory), replays one CUDA graph of the pipeline's kernels, and makes one device-to-host
// copy of keypoints and descriptors. Buffers are sized for the last image size; a new size
// re-plans and re-allocates. An instance is not thread-safe; separate instances are (each has
// its own stream and buffers).
#include <cstddef>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <opencv2/core.hpp>

#include "orbgpu/extractor_config.hpp"
#include "orbgpu/features.hpp"
#include "orbgpu/scale_tables.hpp"
#include "orbgpu/stereo.hpp"

namespace orbgpu {

// A CUDA call failed; what() names the call and CUDA's error string.
class CudaError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// An 8-bit single-channel image already in device memory (pitch in bytes).
struct DeviceImage {
  const std::uint8_t* data = nullptr;
  std::size_t pitch = 0;
  int width = 0;
  int height = 0;
};

class CudaExtractor {
 public:
  // Throws CudaError when no usable device exists, std::invalid_argument for a bad config.
  explicit CudaExtractor(const ExtractorConfig& config = {}, int device = 0);
  ~CudaExtractor();
  CudaExtractor(CudaExtractor&&) noexcept;
  CudaExtractor& operator=(CudaExtractor&&) noexcept;

  Features extract(const cv::Mat& gray, LappingArea lapping = {});
  Features extract(const DeviceImage& image, LappingArea lapping = {});
  StereoFeatures extract_stereo(const cv::Mat& left, const cv::Mat& right,
                                LappingArea left_lapping = {}, LappingArea right_lapping = {});
  // A rectified pair with stereo matching on the device (orbgpu/stereo.hpp), in the same graph.
  StereoFeatures extract_stereo(const cv::Mat& left, const cv::Mat& right,
                                const StereoCalibration& calibration);

  // Asynchronous use: submit returns once the work is queued on stream(); collect waits for it.
  // One submission may be outstanding at a time (std::logic_error otherwise, and when
  // collecting with nothing submitted or with the wrong kind).
  void submit(const cv::Mat& gray, LappingArea lapping = {});
  void submit(const DeviceImage& image, LappingArea lapping = {});
  void submit_stereo(const cv::Mat& left, const cv::Mat& right, LappingArea left_lapping = {},
                     LappingArea right_lapping = {});
  void submit_stereo(const cv::Mat& left, const cv::Mat& right,
                     const StereoCalibration& calibration);
  bool pending() const;
  Features collect();
  StereoFeatures collect_stereo();

  // The last frame's pyramid (image 0 = left), downloaded on request, laid out as ORB-SLAM3's
  // mvImagePyramid (interior views of 19-pixel padded buffers, borders by reflect-101).
  std::vector<cv::Mat> pyramid(int image = 0) const;

  // The cudaStream_t all work is queued on.
  void* stream() const;
  const ScaleTables& scales() const;
  const ExtractorConfig& config() const;

  class Impl;

 private:
  friend std::vector<std::pair<std::string, float>> profile_stages(
      CudaExtractor&, const std::vector<cv::Mat>&, const std::vector<LappingArea>&,
      const StereoCalibration*);
  friend struct PipelineSnapshot snapshot_pipeline(const CudaExtractor&);
  std::unique_ptr<Impl> impl_;
};

}  // namespace orbgpu
