// Resolving the adapter's Auto options from the environment and the machine.
#pragma once

#include <string>

#include "ORBextractor.h"
#include "orbgpu/extractor.hpp"

namespace ORB_SLAM3::adapter {

struct BackendChoice {
  orbgpu::Backend backend;
  std::string reason;  // why, for the construction log line
};

// Auto: $ORBGPU_BACKEND, else Cuda when a device is usable, else Reference. Throws
// std::invalid_argument for a bad $ORBGPU_BACKEND, std::runtime_error when Cuda is forced (in
// code or by the environment) but unavailable.
BackendChoice choose_backend(ORBextractorBackend requested);

// Auto: $ORBGPU_FUSED_OFFSETS ("1" Fused, "0" or unset Separate); throws std::invalid_argument
// for another value.
orbgpu::DescriptorRounding choose_rounding(ORBextractorOffsets requested);

}  // namespace ORB_SLAM3::adapter
