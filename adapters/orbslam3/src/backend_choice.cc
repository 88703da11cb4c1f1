#include "backend_choice.h"

#include <cstdlib>
#include <stdexcept>

namespace ORB_SLAM3::adapter {
namespace {

constexpr const char* kBackendVar = "ORBGPU_BACKEND";
constexpr const char* kFusedVar = "ORBGPU_FUSED_OFFSETS";

// Unset and empty both mean "not set".
std::string env(const char* name) {
  const char* value = std::getenv(name);
  return value ? std::string(value) : std::string();
}

orbgpu::Backend to_orbgpu(ORBextractorBackend b) {
  switch (b) {
    case ORBextractorBackend::Portable: return orbgpu::Backend::Portable;
    case ORBextractorBackend::Cuda: return orbgpu::Backend::Cuda;
    default: return orbgpu::Backend::Reference;
  }
}

BackendChoice checked(BackendChoice choice, const std::string& forced_by) {
  if (choice.backend == orbgpu::Backend::Cuda && !orbgpu::cuda_available())
    throw std::runtime_error("orbgpu: the cuda backend was forced (" + forced_by +
                             ") but no CUDA device is usable, or orbgpu was built without CUDA");
  return choice;
}

}  // namespace

BackendChoice choose_backend(ORBextractorBackend requested) {
  if (requested != ORBextractorBackend::Auto)
    return checked({to_orbgpu(requested), "forced by the constructor"}, "by the constructor");
  const std::string forced = env(kBackendVar);
  if (!forced.empty()) {
    orbgpu::Backend backend;
    try {
      backend = orbgpu::parse_backend(forced);
    } catch (const std::invalid_argument&) {
      throw std::invalid_argument(std::string("orbgpu: ") + kBackendVar + "='" + forced +
                                  "' is not one of reference, portable, cuda");
    }
    const std::string by = std::string(kBackendVar) + "=" + forced;
    return checked({backend, "forced by " + by}, by);
  }
  if (orbgpu::cuda_available()) return {orbgpu::Backend::Cuda, "CUDA device found"};
  return {orbgpu::Backend::Reference, "no CUDA device"};
}

orbgpu::DescriptorRounding choose_rounding(ORBextractorOffsets requested) {
  if (requested == ORBextractorOffsets::Fused) return orbgpu::DescriptorRounding::Fused;
  if (requested == ORBextractorOffsets::Separate) return orbgpu::DescriptorRounding::Separate;
  const std::string value = env(kFusedVar);
  if (value.empty() || value == "0") return orbgpu::DescriptorRounding::Separate;
  if (value == "1") return orbgpu::DescriptorRounding::Fused;
  throw std::invalid_argument(std::string("orbgpu: ") + kFusedVar + "='" + value +
                              "' must be 0 or 1");
}

}  // namespace ORB_SLAM3::adapter
