#include "ORBextractor.h"

#include <iostream>
#include <stdexcept>
#include <string>
#include <utility>

#include "backend_choice.h"
#include "orbgpu/extractor.hpp"

namespace ORB_SLAM3 {
namespace {

// The smallest side orbgpu extracts from: a 16-pixel border around one 35-pixel FAST cell.
constexpr int kMinImageSide = 2 * 16 + 35;

ORBextractorBackend from_orbgpu(orbgpu::Backend backend) {
  switch (backend) {
    case orbgpu::Backend::Portable: return ORBextractorBackend::Portable;
    case orbgpu::Backend::Cuda: return ORBextractorBackend::Cuda;
    default: return ORBextractorBackend::Reference;
  }
}

ORBextractorOptions with_backend(ORBextractorBackend backend) {
  ORBextractorOptions options;
  options.backend = backend;
  return options;
}

}  // namespace

ORBextractor::ORBextractor(int _nfeatures, float _scaleFactor, int _nlevels, int _iniThFAST,
                           int _minThFAST, const ORBextractorOptions& options)
    : nfeatures(_nfeatures),
      scaleFactor(_scaleFactor),
      nlevels(_nlevels),
      iniThFAST(_iniThFAST),
      minThFAST(_minThFAST) {
  const adapter::BackendChoice choice = adapter::choose_backend(options.backend);
  orbgpu::ExtractorConfig config;
  config.nfeatures = nfeatures;
  config.scale_factor = _scaleFactor;
  config.nlevels = nlevels;
  config.ini_th_fast = iniThFAST;
  config.min_th_fast = minThFAST;
  config.rounding = adapter::choose_rounding(options.offsets);
  mpExtractor = std::make_unique<orbgpu::Extractor>(config, choice.backend);

  const orbgpu::ScaleTables& scales = mpExtractor->scales();
  mnFeaturesPerLevel = scales.features_per_level;
  mvScaleFactor = scales.scale_factors;
  mvInvScaleFactor = scales.inv_scale_factors;
  mvLevelSigma2 = scales.sigma2;
  mvInvLevelSigma2 = scales.inv_sigma2;
  mvImagePyramid.resize(nlevels);

  const bool fused = config.rounding == orbgpu::DescriptorRounding::Fused;
  mBackend = from_orbgpu(choice.backend);
  mOffsets = fused ? ORBextractorOffsets::Fused : ORBextractorOffsets::Separate;
  // One write, so that extractors built on several threads do not interleave their lines.
  std::cerr << ("orbgpu: ORBextractor using the " + orbgpu::to_string(choice.backend) +
                " backend (" + choice.reason + (fused ? ", fused BRIEF offsets" : "") + ")\n");
}

ORBextractor::ORBextractor(int _nfeatures, float _scaleFactor, int _nlevels, int _iniThFAST,
                           int _minThFAST, ORBextractorBackend backend)
    : ORBextractor(_nfeatures, _scaleFactor, _nlevels, _iniThFAST, _minThFAST,
                   with_backend(backend)) {}

ORBextractor::~ORBextractor() = default;
ORBextractor::ORBextractor(ORBextractor&&) noexcept = default;
ORBextractor& ORBextractor::operator=(ORBextractor&&) noexcept = default;

int ORBextractor::operator()(cv::InputArray _image, cv::InputArray /*_mask*/,
                             std::vector<cv::KeyPoint>& _keypoints,
                             cv::OutputArray _descriptors, std::vector<int>& vLappingArea) {
  if (_image.empty()) return -1;
  if (vLappingArea.size() < 2)
    throw std::invalid_argument("orbgpu: vLappingArea needs two entries, {begin, end}");

  const cv::Mat image = _image.getMat();
  if (image.type() == CV_8UC1 && image.dims == 2 &&
      (image.cols < kMinImageSide || image.rows < kMinImageSide)) {
    // ORB-SLAM3 finds no keypoints in a frame this small (its cell grid is empty, reached
    // through a division by zero); a robot must not stop on such a frame, so neither do we.
    _keypoints.clear();
    _descriptors.release();
    for (cv::Mat& level : mvImagePyramid) level.release();
    return 0;
  }
  orbgpu::Features features = mpExtractor->extract(image, {vLappingArea[0], vLappingArea[1]});
  mvImagePyramid = mpExtractor->pyramid();
  // As ORB-SLAM3: no keypoints releases the descriptors, otherwise they are written into
  // the caller's matrix (reusing its buffer when the size and type already fit).
  if (features.keypoints.empty())
    _descriptors.release();
  else
    features.descriptors.copyTo(_descriptors);
  _keypoints = std::move(features.keypoints);
  return features.mono_count;
}

}  // namespace ORB_SLAM3
