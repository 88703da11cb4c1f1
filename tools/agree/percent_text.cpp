#include "percent_text.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace orbgpu::agree {

std::string percent_text(double rate, int decimals) {
  const double scale = std::pow(10.0, decimals);
  // The small epsilon keeps exact values like 0.5 from truncating to 49.999.
  const double truncated = std::floor(rate * 100.0 * scale + 1e-6) / scale;
  const double shown = rate < 1.0 ? std::min(truncated, 100.0 - 1.0 / scale) : truncated;
  char text[32];
  std::snprintf(text, sizeof text, "%.*f%%", decimals, shown);
  return text;
}

}  // namespace orbgpu::agree
