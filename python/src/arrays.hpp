#pragma once
// Conversions between NumPy arrays and orbgpu's OpenCV types.
//
// Keypoints are a structured array of KEYPOINT_DTYPE (fields x y size angle response octave, in
// ORB-SLAM3's output order), descriptors an (n, 32) uint8 array, images 2-D uint8 arrays.
#include <utility>
#include <vector>

#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>
#include <opencv2/core.hpp>

#include "orbgpu/features.hpp"
#include "orbgpu/scale_tables.hpp"

namespace orbgpu::python {

// Any CPU array (strides, read-only and non-contiguous arrays included).
using AnyArray = nanobind::ndarray<nanobind::ro, nanobind::device::cpu>;

// numpy.dtype of one keypoint record: x, y, size, angle, response (float32), octave (int32).
nanobind::object keypoint_dtype();

// A 2-D uint8 array as a CV_8UC1 image: a view of the array's memory when its rows are
// contiguous (any row stride), otherwise a copy. Throws std::invalid_argument for other arrays.
cv::Mat image_from_array(const AnyArray& image, const char* what);

nanobind::object keypoints_to_array(const std::vector<cv::KeyPoint>& keypoints);
nanobind::object descriptors_to_array(const cv::Mat& descriptors);
nanobind::object floats_to_array(const std::vector<float>& values);
nanobind::object image_to_array(const cv::Mat& image);  // a copy
// Pyramid levels (e.g. views into the extractor's buffers) copied, then as a list of arrays.
std::vector<cv::Mat> deep_copies(const std::vector<cv::Mat>& levels);
nanobind::list levels_to_list(const std::vector<cv::Mat>& levels);
// {"scale_factors": float32 array, ..., "patch_sizes": int32 array}.
nanobind::dict scale_tables_dict(const ScaleTables& scales);
nanobind::object ints_to_array(const std::vector<int>& values);
// (keypoints, descriptors) of one extraction.
nanobind::tuple features_to_tuple(const Features& features);

// The inverse: a keypoint array (KEYPOINT_DTYPE or any structured array with those fields),
// an (n, 32) uint8 descriptor array and the mono count (-1: all keypoints).
// Throws std::invalid_argument when the arrays do not fit together.
Features features_from_arrays(const nanobind::handle& keypoints, const nanobind::handle& descriptors,
                              int mono_count);

}  // namespace orbgpu::python
