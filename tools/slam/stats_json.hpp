#pragma once
// OUT/stats.json: per frame the state, tracked points and stage times; the run's summary.
#include <filesystem>

#include "slam_options.hpp"
#include "slam_run.hpp"

namespace orbgpu::tools {

// Throws ToolError (usage) when the file cannot be written.
void write_stats_json(const std::filesystem::path& file, const SlamOptions& options, const RunSummary& summary);

}  // namespace orbgpu::tools
