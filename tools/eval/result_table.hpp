#pragma once
// The table of figures, one row per estimate, as plain text (stdout) or Markdown (report.md).
#include <string>

#include "evaluation_run.hpp"

namespace orbgpu::eval_tool {

std::string text_table(const EvaluationRun& run);
std::string markdown_table(const EvaluationRun& run);

/// Estimate `index`'s label (estimate_labels.hpp): its file name, or its run folder where
/// estimates share a file name.
std::string estimate_label(const EvaluationRun& run, std::size_t index);

}  // namespace orbgpu::eval_tool
