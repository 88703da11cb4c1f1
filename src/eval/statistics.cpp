#include "orbgpu/eval/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace orbgpu::eval {

ErrorStatistics summarize(std::vector<double> errors) {
  if (errors.empty()) throw std::invalid_argument("no errors to summarize");
  std::sort(errors.begin(), errors.end());
  ErrorStatistics s;
  s.count = errors.size();
  const double n = static_cast<double>(errors.size());
  double sum = 0, squares = 0;
  for (const double e : errors) {
    sum += e;
    squares += e * e;
  }
  s.mean = sum / n;
  s.rmse = std::sqrt(squares / n);
  double deviations = 0;  // two passes: the one-pass formula cancels badly
  for (const double e : errors) deviations += (e - s.mean) * (e - s.mean);
  s.std = std::sqrt(deviations / n);
  const std::size_t half = errors.size() / 2;
  s.median = errors.size() % 2 == 1 ? errors[half] : 0.5 * (errors[half - 1] + errors[half]);
  s.min = errors.front();
  s.max = errors.back();
  return s;
}

}  // namespace orbgpu::eval
