#pragma once
// Sample times of the sensors: integer nanosecond timestamps on a fixed-rate grid.
#include <cstdint>
#include <vector>

namespace orbgpu::synth {

/// EuRoC MH_01_easy starts at this epoch; synthetic sequences reuse it.
inline constexpr std::int64_t kDefaultStartNs = 1403636579763555584;

/// Timestamps start + round(k * 1e9 / rate) for every k with k / rate < duration_s
/// (`inclusive_end` also keeps the sample at exactly duration_s).
std::vector<std::int64_t> sample_timestamps(std::int64_t start_ns, double duration_s,
                                            double rate_hz, bool inclusive_end = false);

/// Seconds elapsed since `start_ns`.
inline double seconds_since(std::int64_t start_ns, std::int64_t timestamp_ns) {
  return static_cast<double>(timestamp_ns - start_ns) * 1e-9;
}

}  // namespace orbgpu::synth
