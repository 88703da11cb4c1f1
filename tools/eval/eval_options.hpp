#pragma once
// The command line of orbgpu-eval.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "orbgpu/eval/evaluation.hpp"

namespace orbgpu::eval_tool {

struct EvalOptions {
  std::filesystem::path ground_truth;
  std::vector<std::filesystem::path> estimates;
  eval::EvaluationSettings settings;
  bool body_frame = false;
  std::filesystem::path json_path;  ///< empty: no JSON
  std::filesystem::path out_dir;    ///< empty: no report folder
};

/// Parses the command line; std::nullopt when --help was printed. Throws tools::ToolError
/// (status 2) for invalid usage.
std::optional<EvalOptions> parse_eval_options(int argc, char** argv);

/// One line of the settings, e.g. "alignment se3 on all matched poses, ...". `timed`: the
/// trajectories are associated by time (else by frame index).
std::string settings_text(const EvalOptions& options, bool timed);

}  // namespace orbgpu::eval_tool
