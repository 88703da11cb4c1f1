#pragma once
// The names orbgpu-eval gives its estimates in the tables and the figures' legends.
#include <filesystem>
#include <string>
#include <vector>

namespace orbgpu::eval_tool {

/// One label per path, in order. A file name no other estimate shares is its label
/// ("gpu.txt"). Estimates that share a file name (orbgpu-slam writes CameraTrajectory.txt into
/// every run folder) are named by their folders below the deepest folder they all lie in:
/// OUT/runs/seq/cuda/threaded-2/CameraTrajectory.txt and
/// OUT/runs/seq/reference/threaded-1/CameraTrajectory.txt become "cuda/threaded-2" and
/// "reference/threaded-1". Where that leaves nothing (a file in that folder itself, the same
/// file twice) the path as given is the label.
std::vector<std::string> estimate_labels(const std::vector<std::filesystem::path>& paths);

}  // namespace orbgpu::eval_tool
