#pragma once
// --out-dir: report.md with the table, the settings and the plots.
#include <filesystem>

#include "evaluation_run.hpp"

namespace orbgpu::eval_tool {

/// Creates `dir` if needed and writes report.md and the figures; throws tools::ToolError
/// (status 2) if it cannot.
void write_report_dir(const std::filesystem::path& dir, const EvaluationRun& run, const EvalOptions& options);

}  // namespace orbgpu::eval_tool
