#pragma once
// The host view of one stereo pair handed to the matchers: validated keypoints, descriptors as
// 32-bit words and the two pyramids (docs/algorithm.md S.2).
#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include "orbgpu/arith/stereo.hpp"
#include "orbgpu/features.hpp"
#include "orbgpu/scale_tables.hpp"
#include "orbgpu/stereo.hpp"

namespace orbgpu::stereo {

struct HostPoints {
  const std::vector<arith::StereoPoint>* points;
  arith::StereoPoint operator[](int i) const { return (*points)[static_cast<size_t>(i)]; }
};

struct HostLevels {
  const std::vector<cv::Mat>* left_levels;
  const std::vector<cv::Mat>* right_levels;
  static arith::StereoLevel view(const cv::Mat& m) {
    return {m.data, static_cast<int>(m.step), m.cols, m.rows};
  }
  arith::StereoLevel left(int l) const { return view((*left_levels)[static_cast<size_t>(l)]); }
  arith::StereoLevel right(int l) const { return view((*right_levels)[static_cast<size_t>(l)]); }
};

struct StereoInputs {
  std::vector<arith::StereoPoint> left, right;
  std::vector<std::uint32_t> left_desc, right_desc;  // 8 words per keypoint
  const std::vector<cv::Mat>* left_levels = nullptr;
  const std::vector<cv::Mat>* right_levels = nullptr;
  int rows = 0;  // of the level-0 images
  float fx = 0.0f;
  arith::StereoParams params{};
};

// Checks everything match_stereo promises to reject and converts the inputs. `scales` must
// outlive the result (params point into it).
StereoInputs make_stereo_inputs(const Features& left, const Features& right,
                                const std::vector<cv::Mat>& left_levels,
                                const std::vector<cv::Mat>& right_levels,
                                const ScaleTables& scales, const StereoCalibration& calibration);

// The recorded (SAD, keypoint) pairs of S.3.8 become final after the median test of S.3.9.
struct RecordedMatch {
  int sad;
  int index;
};

// The floor(n/2)-th smallest recorded SAD (0-based) through the two histogram levels the CUDA
// median kernel uses; `recorded` must not be empty.
int median_sad(const std::vector<RecordedMatch>& recorded);

// The two host matchers; each fills `out` (already sized, all -1).
void match_reference(const StereoInputs& in, StereoMatches& out);
void match_portable(const StereoInputs& in, StereoMatches& out);

}  // namespace orbgpu::stereo
