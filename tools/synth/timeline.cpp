#include "synth/timeline.hpp"

#include <cmath>
#include <stdexcept>

namespace orbgpu::synth {

std::vector<std::int64_t> sample_timestamps(std::int64_t start_ns, double duration_s,
                                            double rate_hz, bool inclusive_end) {
  if (!(rate_hz > 0) || !(duration_s > 0)) {
    throw std::invalid_argument("sample_timestamps: rate and duration must be positive");
  }
  // A tolerance keeps e.g. 1 s at 20 Hz at exactly 20 (or 21 inclusive) samples.
  const double samples = duration_s * rate_hz;
  const auto count = static_cast<std::int64_t>(
      inclusive_end ? std::floor(samples + 1e-9) + 1 : std::ceil(samples - 1e-9));
  std::vector<std::int64_t> timestamps;
  timestamps.reserve(static_cast<std::size_t>(count));
  for (std::int64_t k = 0; k < count; ++k) {
    timestamps.push_back(start_ns + std::llround(static_cast<double>(k) * 1e9 / rate_hz));
  }
  return timestamps;
}

}  // namespace orbgpu::synth
