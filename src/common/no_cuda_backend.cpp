// Linked in builds without a CUDA compiler.
#include <stdexcept>

#include "cuda_backend_factory.hpp"

namespace orbgpu {

bool cuda_device_available() { return false; }

std::unique_ptr<BackendImpl> make_cuda_backend(const ExtractorConfig&) {
  throw std::runtime_error("orbgpu was built without CUDA: the Cuda backend is unavailable");
}

}  // namespace orbgpu
