// device_memory_use() on the current CUDA device (the no-CUDA build uses
// src/common/no_cuda_device_memory.cpp).
#include <cuda_runtime.h>

#include <stdexcept>
#include <string>

#include "../common/device_memory.hpp"

namespace orbgpu {

DeviceMemoryUse device_memory_use() {
  int devices = 0;
  if (cudaGetDeviceCount(&devices) != cudaSuccess || devices == 0) {
    cudaGetLastError();  // clear the sticky "no device" error
    return {};
  }
  std::size_t free_bytes = 0, total_bytes = 0;
  const cudaError_t status = cudaMemGetInfo(&free_bytes, &total_bytes);
  if (status != cudaSuccess) {
    throw std::runtime_error(std::string("orbgpu: cudaMemGetInfo failed: ") +
                             cudaGetErrorString(status));
  }
  DeviceMemoryUse use;
  use.available = true;
  use.used_bytes = total_bytes - free_bytes;
  use.total_bytes = total_bytes;
  return use;
}

}  // namespace orbgpu
