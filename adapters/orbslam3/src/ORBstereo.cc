#include "ORBstereo.h"

#include <stdexcept>

#include "orbgpu/stereo.hpp"

namespace ORB_SLAM3 {
namespace {

// The matcher reads the scale factors and level sizes; the rest of the tables is unused.
orbgpu::ScaleTables scales_of(ORBextractor& e) {
  orbgpu::ScaleTables t;
  t.scale_factors = e.GetScaleFactors();
  t.inv_scale_factors = e.GetInverseScaleFactors();
  t.sigma2 = e.GetScaleSigmaSquares();
  t.inv_sigma2 = e.GetInverseScaleSigmaSquares();
  return t;
}

orbgpu::Features features_of(const std::vector<cv::KeyPoint>& keys, const cv::Mat& descriptors) {
  orbgpu::Features f;
  f.keypoints = keys;
  f.descriptors = descriptors;
  f.mono_count = static_cast<int>(keys.size());
  return f;
}

}  // namespace

void ComputeStereoMatches(ORBextractor* extractorLeft, ORBextractor* extractorRight,
                          const std::vector<cv::KeyPoint>& keysLeft, const cv::Mat& descriptorsLeft,
                          const std::vector<cv::KeyPoint>& keysRight,
                          const cv::Mat& descriptorsRight, float mbf, float fx,
                          std::vector<float>& mvuRight, std::vector<float>& mvDepth) {
  if (!extractorLeft || !extractorRight)
    throw std::invalid_argument("ORB_SLAM3::ComputeStereoMatches: null extractor");
  const orbgpu::StereoCalibration calibration{fx, mbf};
  calibration.validate();
  // Like the Frame constructor: no left keypoints, no matching and empty arrays.
  if (keysLeft.empty()) {
    mvuRight.clear();
    mvDepth.clear();
    return;
  }
  orbgpu::StereoMatches m = orbgpu::match_stereo(
      features_of(keysLeft, descriptorsLeft), features_of(keysRight, descriptorsRight),
      extractorLeft->mvImagePyramid, extractorRight->mvImagePyramid, scales_of(*extractorLeft),
      calibration,
      extractorLeft->GetBackend() == ORBextractorBackend::Reference ? orbgpu::StereoMatcher::Reference
                                                                     : orbgpu::StereoMatcher::Portable);
  mvuRight.swap(m.u_right);
  mvDepth.swap(m.depth);
}

}  // namespace ORB_SLAM3
