#pragma once
// Summary statistics of a set of errors (the figures evo reports).
#include <cstddef>
#include <vector>

namespace orbgpu::eval {

struct ErrorStatistics {
  std::size_t count = 0;
  double rmse = 0, mean = 0, median = 0;
  double std = 0;  ///< Population standard deviation (divides by count).
  double min = 0, max = 0;
};

/// Throws std::invalid_argument for an empty set. The median of an even count is the mean of
/// the two middle values.
ErrorStatistics summarize(std::vector<double> errors);

}  // namespace orbgpu::eval
