#pragma once
// Internal: how much memory the current CUDA device has in use, for the soak test
// (tests/soak). Builds without CUDA answer "not available".
#include <cstddef>

namespace orbgpu {

struct DeviceMemoryUse {
  bool available = false;       // false without CUDA or without a usable device
  std::size_t used_bytes = 0;   // total - free, all processes on the device (cudaMemGetInfo)
  std::size_t total_bytes = 0;
};

// Throws std::runtime_error when a CUDA device exists but cannot be queried.
DeviceMemoryUse device_memory_use();

}  // namespace orbgpu
