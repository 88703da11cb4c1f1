#pragma once
// The table of figures, one row per estimate, as plain text (stdout) or Markdown (report.md).
#include <string>

#include "evaluation_run.hpp"

namespace orbgpu::eval_tool {

std::string text_table(const EvaluationRun& run);
std::string markdown_table(const EvaluationRun& run);

/// "gpu.txt" or, when two estimates share a file name, the path as given.
std::string estimate_label(const EvaluationRun& run, std::size_t index);

}  // namespace orbgpu::eval_tool
