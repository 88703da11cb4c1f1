#pragma once
// The summary orbgpu-agree prints on stdout.
#include <string>

#include "agree_options.hpp"
#include "comparison_run.hpp"

namespace orbgpu::agree {

std::string summary_table(const ComparisonRun& run, const AgreeOptions& options);

}  // namespace orbgpu::agree
