#include "orbgpu/extractor.hpp"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <stdexcept>

#include "../cpu_reference/reference_primitives.hpp"
#include "../portable/portable_primitives.hpp"
#include "cuda_backend_factory.hpp"
#include "host_pipeline.hpp"
#include "input_checks.hpp"

namespace orbgpu {

std::string to_string(Backend backend) {
  switch (backend) {
    case Backend::Reference: return "reference";
    case Backend::Portable: return "portable";
    case Backend::Cuda: return "cuda";
  }
  return "unknown";
}

Backend parse_backend(const std::string& name) {
  std::string s = name;
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  if (s == "reference") return Backend::Reference;
  if (s == "portable") return Backend::Portable;
  if (s == "cuda") return Backend::Cuda;
  throw std::invalid_argument("unknown backend '" + name + "' (expected reference, portable or cuda)");
}

bool cuda_available() { return cuda_device_available(); }

Extractor::Extractor(const ExtractorConfig& config, Backend backend)
    : config_(config), scales_(ScaleTables::compute(config)), backend_(backend) {
  switch (backend) {
    case Backend::Reference:
      impl_ = std::make_unique<HostPipeline>(config, make_reference_primitives(),
                                             StereoMatcher::Reference);
      break;
    case Backend::Portable:
      impl_ = std::make_unique<HostPipeline>(config, make_portable_primitives(),
                                             StereoMatcher::Portable);
      break;
    case Backend::Cuda:
      impl_ = make_cuda_backend(config);
      break;
  }
}

Extractor::~Extractor() = default;
Extractor::Extractor(Extractor&&) noexcept = default;
Extractor& Extractor::operator=(Extractor&&) noexcept = default;

Features Extractor::extract(const cv::Mat& gray, LappingArea lapping) {
  check_input_image(gray, "input image");
  return impl_->extract(gray, lapping);
}

StereoFeatures Extractor::extract_stereo(const cv::Mat& left, const cv::Mat& right,
                                         LappingArea left_lapping, LappingArea right_lapping) {
  check_input_image(left, "left image");
  check_input_image(right, "right image");
  return impl_->extract_stereo(left, right, left_lapping, right_lapping, nullptr);
}

StereoFeatures Extractor::extract_stereo(const cv::Mat& left, const cv::Mat& right,
                                         const StereoCalibration& calibration) {
  check_stereo_input(left, right, calibration);
  return impl_->extract_stereo(left, right, calibration, nullptr);
}

namespace {

// Resets `times`, runs `call` (which sets the parts), then sets the total; when `call` throws,
// `times` is left reset rather than holding the parts of a call that did not finish.
template <class Call>
StereoFeatures timed_call(ExtractionTimes& times, Call&& call) {
  using Clock = std::chrono::steady_clock;
  times = ExtractionTimes{};
  const auto start = Clock::now();
  try {
    StereoFeatures out = call();
    times.total_ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
    return out;
  } catch (...) {
    times = ExtractionTimes{};
    throw;
  }
}

}  // namespace

StereoFeatures Extractor::extract_stereo(const cv::Mat& left, const cv::Mat& right,
                                         LappingArea left_lapping, LappingArea right_lapping,
                                         ExtractionTimes& times) {
  return timed_call(times, [&] {
    check_input_image(left, "left image");
    check_input_image(right, "right image");
    return impl_->extract_stereo(left, right, left_lapping, right_lapping, &times);
  });
}

StereoFeatures Extractor::extract_stereo(const cv::Mat& left, const cv::Mat& right,
                                         const StereoCalibration& calibration, ExtractionTimes& times) {
  return timed_call(times, [&] {
    check_stereo_input(left, right, calibration);
    return impl_->extract_stereo(left, right, calibration, &times);
  });
}

std::vector<cv::Mat> Extractor::pyramid() const { return impl_->pyramid(); }
std::vector<cv::Mat> Extractor::stereo_pyramid(int image) const {
  return impl_->stereo_pyramid(image);
}
const ExtractorConfig& Extractor::config() const { return config_; }
const ScaleTables& Extractor::scales() const { return scales_; }
Backend Extractor::backend() const { return backend_; }

}  // namespace orbgpu
