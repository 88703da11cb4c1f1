#pragma once
// orbgpu's ORB extractor: ORB-SLAM3's ORBextractor, bit for bit, on one of three backends.
//
//   orbgpu::Extractor ex(orbgpu::ExtractorConfig{}, orbgpu::Backend::Cuda);
//   orbgpu::Features f = ex.extract(gray, orbgpu::LappingArea::monocular());
#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "orbgpu/extraction_times.hpp"
#include "orbgpu/extractor_config.hpp"
#include "orbgpu/features.hpp"
#include "orbgpu/scale_tables.hpp"
#include "orbgpu/stereo.hpp"

namespace orbgpu {

enum class Backend {
  Reference,  // ORB-SLAM3's algorithm on OpenCV's own primitives (the ground truth)
  Portable,   // the same pipeline on orbgpu's host/device arithmetic, no OpenCV image calls
  Cuda,       // the whole pipeline on the GPU
};

std::string to_string(Backend backend);
// "reference", "portable" or "cuda" (case-insensitive); throws std::invalid_argument otherwise.
Backend parse_backend(const std::string& name);
// Whether a CUDA device is usable (false in builds without CUDA).
bool cuda_available();

class BackendImpl;

class Extractor {
 public:
  // Throws std::invalid_argument for a bad config, std::runtime_error when the backend is
  // unavailable (e.g. Cuda without a device).
  explicit Extractor(const ExtractorConfig& config = {}, Backend backend = Backend::Reference);
  ~Extractor();
  Extractor(Extractor&&) noexcept;
  Extractor& operator=(Extractor&&) noexcept;

  // Extracts from an 8-bit single-channel image (any step, ROIs included). Throws
  // std::invalid_argument for an empty image, another type, or one smaller than 67x67 (ORB's
  // 16-pixel border around at least one 35-pixel cell). Pyramid levels too small for a cell
  // contribute no keypoints (ORB-SLAM3 itself is undefined there).
  Features extract(const cv::Mat& gray, LappingArea lapping = {});

  // Both images of a stereo pair; on the Cuda backend they go through the same launches.
  StereoFeatures extract_stereo(const cv::Mat& left, const cv::Mat& right,
                                LappingArea left_lapping = {}, LappingArea right_lapping = {});

  // A rectified pinhole pair as ORB-SLAM3's stereo Frame processes it: both images with lapping
  // {0, 0}, then stereo matching (orbgpu/stereo.hpp) into StereoFeatures::matches. Throws
  // std::invalid_argument for images of unequal size or a bad calibration.
  StereoFeatures extract_stereo(const cv::Mat& left, const cv::Mat& right,
                                const StereoCalibration& calibration);

  // The same two calls, returning the same features; `times` receives where this call's time
  // went (orbgpu/extraction_times.hpp). When the call throws, `times` is left empty.
  StereoFeatures extract_stereo(const cv::Mat& left, const cv::Mat& right, LappingArea left_lapping,
                                LappingArea right_lapping, ExtractionTimes& times);
  StereoFeatures extract_stereo(const cv::Mat& left, const cv::Mat& right,
                                const StereoCalibration& calibration, ExtractionTimes& times);

  // The pyramid of image `image` (0 = left, 1 = right) of the last stereo extraction.
  std::vector<cv::Mat> stereo_pyramid(int image) const;

  // The pyramid of the last extracted image (the left one of a pair), as ORB-SLAM3's
  // mvImagePyramid: level l is the interior view of a buffer padded by 19 pixels per side.
  std::vector<cv::Mat> pyramid() const;

  const ExtractorConfig& config() const;
  const ScaleTables& scales() const;
  Backend backend() const;

 private:
  ExtractorConfig config_;
  ScaleTables scales_;
  Backend backend_;
  std::unique_ptr<BackendImpl> impl_;
};

}  // namespace orbgpu
