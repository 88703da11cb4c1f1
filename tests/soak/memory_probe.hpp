#pragma once
// Host and device memory in use, as the soak run reports them.
#include <cstddef>
#include <string>

namespace orbgpu::soak {

// Resident set size of this process from /proc/self/statm (bytes); throws std::runtime_error
// where that file cannot be read.
std::size_t host_rss_bytes();

struct MemorySample {
  std::size_t host_rss = 0;
  bool device_available = false;
  std::size_t device_used = 0;
};

MemorySample sample_memory();
std::string mib(std::size_t bytes);

}  // namespace orbgpu::soak
