#pragma once
// The seam between the common code and the CUDA backend (src/cuda, or a stub without CUDA).
#include <memory>

#include "backend_impl.hpp"
#include "orbgpu/extractor_config.hpp"

namespace orbgpu {

bool cuda_device_available();
// Throws std::runtime_error when CUDA is not built in or no device is usable.
std::unique_ptr<BackendImpl> make_cuda_backend(const ExtractorConfig& config);

}  // namespace orbgpu
