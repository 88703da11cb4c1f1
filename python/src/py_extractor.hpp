#pragma once
// What a Python orbgpu.Extractor holds: the extractor, the lock of its extractions and the
// mono count of the last one. Every call into the extractor runs through run(), which releases
// the GIL and takes the lock (one extraction per instance at a time; instances run in parallel).
#include <mutex>
#include <utility>

#include <nanobind/nanobind.h>

#include "orbgpu/extractor.hpp"

namespace orbgpu::python {

class PyExtractor {
 public:
  PyExtractor(const ExtractorConfig& config, Backend backend) : extractor_(config, backend) {}

  template <typename Call>
  auto run(Call&& call) {
    nanobind::gil_scoped_release released;
    std::lock_guard<std::mutex> lock(mutex_);
    return std::forward<Call>(call)(extractor_);
  }

  const Extractor& extractor() const { return extractor_; }
  int mono_count() const { return mono_count_; }
  void set_mono_count(int n) { mono_count_ = n; }

 private:
  Extractor extractor_;
  std::mutex mutex_;
  int mono_count_ = 0;
};

// Extractor.extract_stereo's result: both sides as (keypoints, descriptors) and the matches.
struct PyStereoFeatures {
  nanobind::tuple left, right;
  int left_mono_count = 0, right_mono_count = 0;
  nanobind::object u_right, depth;  // float32, one per left keypoint (empty without matching)
  StereoFeatures native;            // the same, for the stereo dump functions
};
// Both sides; u_right and depth empty (the calibrated extract_stereo fills them).
PyStereoFeatures to_python(const StereoFeatures& features);

// The stereo-matching part of the bindings (stereo_binding.cpp): StereoCalibration, the
// calibrated Extractor.extract_stereo, Extractor.stereo_pyramid and match_stereo.
void bind_stereo_matching(nanobind::module_& m, nanobind::class_<PyExtractor>& extractor);

}  // namespace orbgpu::python
