#pragma once
// Reading and writing trajectory files: TUM, KITTI poses and EuRoC CSV, with format detection.
//
//   TUM        "timestamp tx ty tz qx qy qz qw", timestamps in seconds or EuRoC nanoseconds
//   KITTI      12 numbers a line (row-major 3x4 [R|t]), the frame index is the line
//   EuRoC CSV  "timestamp_ns,px,py,pz,qw,qx,qy,qz[,...]" (ground truth and mocap files)
//
// Blank lines and lines starting with '#' are comments; any other line that does not parse
// throws orbgpu::io::DatasetError naming the file and line.
#include <filesystem>
#include <string>

#include "orbgpu/eval/trajectory.hpp"

namespace orbgpu::eval {

enum class TrajectoryFormat { tum, kitti, euroc_csv };
enum class TimeUnit { none, seconds, nanoseconds };

std::string to_string(TrajectoryFormat format);

/// A trajectory with where it came from and how its file was read.
struct TrajectoryFile {
  std::filesystem::path path;
  TrajectoryFormat format = TrajectoryFormat::tum;
  TimeUnit time_unit = TimeUnit::none;  ///< Unit of the file's timestamps (none for KITTI).
  Trajectory trajectory;                ///< Timestamps always in seconds.

  /// E.g. "TUM, timestamps in nanoseconds, 1200 poses".
  std::string description() const;
};

/// Looks at the first data line: commas mean EuRoC CSV, 8 fields TUM, 12 fields KITTI.
TrajectoryFormat detect_trajectory_format(const std::filesystem::path& file);

/// Reads a trajectory file in the detected format. Timestamps must be strictly increasing.
TrajectoryFile read_trajectory_file(const std::filesystem::path& file);
/// Reads `file` as `format`; a TUM file's time unit is detected from its timestamps.
TrajectoryFile read_trajectory_file(const std::filesystem::path& file, TrajectoryFormat format);

/// Writers; numbers are written so that they read back exactly. TUM writes seconds; EuRoC CSV
/// rounds timestamps to whole nanoseconds. Throw std::runtime_error if the file cannot be written.
void write_tum(const std::filesystem::path& file, const Trajectory& trajectory);
void write_kitti(const std::filesystem::path& file, const Trajectory& trajectory);
void write_euroc_csv(const std::filesystem::path& file, const Trajectory& trajectory);

}  // namespace orbgpu::eval
