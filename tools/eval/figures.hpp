#pragma once
// The PNG plots of --out-dir.
#include <filesystem>
#include <string>
#include <vector>

#include "evaluation_run.hpp"

namespace orbgpu::eval_tool {

struct Figure {
  std::string file;     ///< name inside the report folder
  std::string caption;
};

/// Writes trajectories_top.png (estimates after alignment over the ground truth, seen along the
/// ground truth's flattest axis), ate_over_time.png and, when any estimate has KITTI segments,
/// kitti_error_vs_length.png; nothing when built without PNG output (ORBGPU_IMAGE_CODECS=OFF).
/// Throws tools::ToolError (status 2) if a file cannot be written.
std::vector<Figure> write_figures(const std::filesystem::path& dir, const EvaluationRun& run);

}  // namespace orbgpu::eval_tool
