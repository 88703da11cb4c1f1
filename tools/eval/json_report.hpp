#pragma once
// --json: every figure and the settings.
#include <filesystem>

#include <nlohmann/json.hpp>

#include "evaluation_run.hpp"

namespace orbgpu::eval_tool {

nlohmann::json json_report(const EvaluationRun& run, const EvalOptions& options);

/// Throws tools::ToolError (status 2) if the file cannot be written.
void write_json_report(const std::filesystem::path& file, const EvaluationRun& run, const EvalOptions& options);

}  // namespace orbgpu::eval_tool
