// device_memory_use() of builds without the Cuda backend (src/cuda/device_memory.cpp otherwise).
#include "device_memory.hpp"

namespace orbgpu {

DeviceMemoryUse device_memory_use() { return {}; }

}  // namespace orbgpu
