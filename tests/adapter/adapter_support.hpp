// Shared helpers of the ORB-SLAM3 adapter tests.
#pragma once

#include <cctype>
#include <cstdlib>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "ORBextractor.h"
#include "orbgpu/dump.hpp"
#include "orbgpu/extractor.hpp"

namespace orbgpu::test {

// Sets (or, with nullopt, unsets) an environment variable for one scope.
class ScopedEnv {
 public:
  ScopedEnv(std::string name, const std::optional<std::string>& value) : name_(std::move(name)) {
    if (const char* old = std::getenv(name_.c_str())) old_ = old;
    apply(value);
  }
  ~ScopedEnv() { apply(old_); }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

 private:
  void apply(const std::optional<std::string>& value) const {
    if (value)
      ::setenv(name_.c_str(), value->c_str(), 1);
    else
      ::unsetenv(name_.c_str());
  }
  std::string name_;
  std::optional<std::string> old_;
};

// The adapter's outputs in the golden dump format.
inline std::string adapter_dump(const std::vector<cv::KeyPoint>& keypoints,
                                const cv::Mat& descriptors, int mono, cv::Size image_size) {
  Features f;
  f.keypoints = keypoints;
  f.descriptors = descriptors;
  f.mono_count = mono;
  return format_dump(f, image_size);
}

inline ORB_SLAM3::ORBextractor make_adapter(const ExtractorConfig& c,
                                            ORB_SLAM3::ORBextractorBackend backend) {
  return ORB_SLAM3::ORBextractor(c.nfeatures, c.scale_factor, c.nlevels, c.ini_th_fast,
                                 c.min_th_fast, backend);
}

inline std::string backend_name(ORB_SLAM3::ORBextractorBackend b) {
  switch (b) {
    case ORB_SLAM3::ORBextractorBackend::Reference: return "Reference";
    case ORB_SLAM3::ORBextractorBackend::Portable: return "Portable";
    case ORB_SLAM3::ORBextractorBackend::Cuda: return "Cuda";
    default: return "Auto";
  }
}

// Tests that force Cuda skip with this reason where it is missing:
//   if (cuda_missing(backend)) GTEST_SKIP() << kNoCuda;
inline constexpr const char* kNoCuda = "no usable CUDA device (or orbgpu built without CUDA)";
inline bool cuda_missing(ORB_SLAM3::ORBextractorBackend backend) {
  return backend == ORB_SLAM3::ORBextractorBackend::Cuda && !cuda_available();
}

// Gtest parameter names may hold only letters, digits and underscores.
inline std::string test_name(std::string s) {
  for (char& ch : s)
    if (!isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return s;
}

}  // namespace orbgpu::test
