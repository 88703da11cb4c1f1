#pragma once
// --out-dir: report.md next to agreement.png and overlay.png.
#include <string>

#include "agree_options.hpp"
#include "comparison_run.hpp"

namespace orbgpu::agree {

// with_figures: whether agreement.png (and overlay.png where the run has an overlay) exist.
std::string markdown_report(const ComparisonRun& run, const AgreeOptions& options, bool with_figures);

// Writes report.md, agreement.png and overlay.png (figures only where can_write_png());
// throws ToolError (usage) when it cannot.
void write_report_dir(const std::string& dir, const ComparisonRun& run, const AgreeOptions& options);

}  // namespace orbgpu::agree
