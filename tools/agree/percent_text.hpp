#pragma once
// Percentages for reports, truncated rather than rounded so that anything short of full
// agreement never reads "100%".
#include <string>

namespace orbgpu::agree {

// percent_text(0.999996, 3) == "99.999%", percent_text(1.0, 3) == "100.000%".
std::string percent_text(double rate, int decimals = 3);

}  // namespace orbgpu::agree
