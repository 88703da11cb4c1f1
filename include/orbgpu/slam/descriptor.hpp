#pragma once
// Hamming distance of two 256-bit ORB descriptors.
#include <cstdint>
#include <cstring>

namespace orbgpu::slam {

inline int descriptor_distance(const unsigned char* a, const unsigned char* b) {
  int d = 0;
  for (int i = 0; i < 32; i += 8) {
    std::uint64_t x, y;
    std::memcpy(&x, a + i, 8);
    std::memcpy(&y, b + i, 8);
    d += __builtin_popcountll(x ^ y);
  }
  return d;
}

}  // namespace orbgpu::slam
