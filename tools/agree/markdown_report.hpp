#pragma once
// --out-dir: report.md next to agreement.png and overlay.png.
#include <string>

#include "agree_options.hpp"
#include "comparison_run.hpp"

namespace orbgpu::agree {

std::string markdown_report(const ComparisonRun& run, const AgreeOptions& options, bool has_overlay);

// Writes report.md, agreement.png and overlay.png; throws ToolError (usage) when it cannot.
void write_report_dir(const std::string& dir, const ComparisonRun& run, const AgreeOptions& options);

}  // namespace orbgpu::agree
