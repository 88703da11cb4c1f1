#include "memory_probe.hpp"

#include <cstdio>
#include <fstream>
#include <stdexcept>

#include <unistd.h>

#include "common/device_memory.hpp"

namespace orbgpu::soak {

std::size_t host_rss_bytes() {
  std::ifstream statm("/proc/self/statm");
  std::size_t size_pages = 0, resident_pages = 0;
  if (!(statm >> size_pages >> resident_pages)) {
    throw std::runtime_error("orbgpu_soak: cannot read /proc/self/statm");
  }
  return resident_pages * static_cast<std::size_t>(::sysconf(_SC_PAGESIZE));
}

MemorySample sample_memory() {
  MemorySample s;
  s.host_rss = host_rss_bytes();
  const DeviceMemoryUse device = device_memory_use();
  s.device_available = device.available;
  s.device_used = device.used_bytes;
  return s;
}

std::string mib(std::size_t bytes) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f MiB", static_cast<double>(bytes) / (1024.0 * 1024.0));
  return text;
}

}  // namespace orbgpu::soak
