#pragma once
// Deterministic random numbers: the same seed gives the same stream on every platform
// (std::normal_distribution is implementation-defined, so it is not used).
#include <cstdint>

namespace orbgpu::synth {

class Random {
 public:
  explicit Random(std::uint64_t seed);
  /// An independent stream for (seed, a, b), e.g. one per frame and camera.
  static Random stream(std::uint64_t seed, std::uint64_t a, std::uint64_t b = 0);

  std::uint64_t next_u64();
  /// Uniform in [0, 1).
  double uniform();
  double uniform(double low, double high) { return low + (high - low) * uniform(); }
  /// Standard normal.
  double gaussian();

 private:
  std::uint64_t state_[4];
  bool has_spare_ = false;
  double spare_ = 0.0;
};

}  // namespace orbgpu::synth
