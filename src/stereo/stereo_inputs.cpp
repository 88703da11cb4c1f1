#include "stereo_inputs.hpp"

#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

namespace orbgpu::stereo {
namespace {

std::vector<arith::StereoPoint> to_points(const std::vector<cv::KeyPoint>& kps, int levels,
                                          cv::Size image, const char* side) {
  std::vector<arith::StereoPoint> out;
  out.reserve(kps.size());
  for (size_t i = 0; i < kps.size(); ++i) {
    const cv::KeyPoint& k = kps[i];
    const bool inside = std::isfinite(k.pt.x) && std::isfinite(k.pt.y) && k.pt.x >= 0.0f &&
                        k.pt.y >= 0.0f && k.pt.x < static_cast<float>(image.width) &&
                        k.pt.y < static_cast<float>(image.height);
    if (!inside || k.octave < 0 || k.octave >= levels)
      throw std::invalid_argument("orbgpu: match_stereo: " + std::string(side) + " keypoint " +
                                  std::to_string(i) + " (x " + std::to_string(k.pt.x) + ", y " +
                                  std::to_string(k.pt.y) + ", octave " +
                                  std::to_string(k.octave) +
                                  ") lies outside the image or the pyramid");
    out.push_back({k.pt.x, k.pt.y, k.octave});
  }
  return out;
}

std::vector<std::uint32_t> to_words(const cv::Mat& desc, size_t count, const char* side) {
  if (count == 0) return {};
  if (desc.type() != CV_8UC1 || desc.cols != 32 || static_cast<size_t>(desc.rows) != count)
    throw std::invalid_argument("orbgpu: match_stereo: the " + std::string(side) +
                                " descriptors must be a " + std::to_string(count) +
                                " x 32 CV_8U matrix, one row per keypoint");
  std::vector<std::uint32_t> words(count * 8);
  for (size_t i = 0; i < count; ++i)
    std::memcpy(&words[i * 8], desc.ptr(static_cast<int>(i)), 32);
  return words;
}

void check_pyramids(const std::vector<cv::Mat>& left, const std::vector<cv::Mat>& right,
                    const ScaleTables& scales) {
  const size_t n = static_cast<size_t>(scales.levels());
  if (left.size() != n || right.size() != n)
    throw std::invalid_argument("orbgpu: match_stereo: both pyramids need " + std::to_string(n) +
                                " levels (got " + std::to_string(left.size()) + " and " +
                                std::to_string(right.size()) + ")");
  if (left[0].size() != right[0].size())
    throw std::invalid_argument("orbgpu: match_stereo: the left image is " +
                                std::to_string(left[0].cols) + "x" + std::to_string(left[0].rows) +
                                " but the right image is " + std::to_string(right[0].cols) + "x" +
                                std::to_string(right[0].rows) + "; a rectified pair has equal sizes");
  for (size_t l = 0; l < n; ++l) {
    const cv::Size expected = scales.level_size(left[0].size(), static_cast<int>(l));
    for (const cv::Mat* m : {&left[l], &right[l]})
      if (m->type() != CV_8UC1 || m->size() != expected)
        throw std::invalid_argument("orbgpu: match_stereo: pyramid level " + std::to_string(l) +
                                    " must be " + std::to_string(expected.width) + "x" +
                                    std::to_string(expected.height) + " CV_8UC1");
  }
}

}  // namespace

StereoInputs make_stereo_inputs(const Features& left, const Features& right,
                                const std::vector<cv::Mat>& left_levels,
                                const std::vector<cv::Mat>& right_levels,
                                const ScaleTables& scales, const StereoCalibration& calibration) {
  calibration.validate();
  check_pyramids(left_levels, right_levels, scales);
  StereoInputs in;
  const cv::Size image = left_levels[0].size();
  in.left = to_points(left.keypoints, scales.levels(), image, "left");
  in.right = to_points(right.keypoints, scales.levels(), image, "right");
  in.left_desc = to_words(left.descriptors, in.left.size(), "left");
  in.right_desc = to_words(right.descriptors, in.right.size(), "right");
  in.left_levels = &left_levels;
  in.right_levels = &right_levels;
  in.rows = image.height;
  in.fx = calibration.fx;
  in.params.bf = calibration.bf;
  in.params.max_d = arith::stereo_max_disparity(calibration.fx, calibration.bf);
  in.params.scale = scales.scale_factors.data();
  in.params.inv_scale = scales.inv_scale_factors.data();
  return in;
}

}  // namespace orbgpu::stereo
