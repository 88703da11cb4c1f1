#pragma once
// Writing trajectories in the TUM format: "timestamp tx ty tz qx qy qz qw" a line, the
// timestamp as in the input (EuRoC nanoseconds), the pose of cam0 in the world.
#include <filesystem>
#include <string>
#include <vector>

#include "orbgpu/slam/slam_system.hpp"

namespace orbgpu::slam {

std::string tum_line(const PoseStamped& pose);
// Throws std::runtime_error when the file cannot be written.
void write_tum(const std::filesystem::path& file, const std::vector<PoseStamped>& poses);

}  // namespace orbgpu::slam
