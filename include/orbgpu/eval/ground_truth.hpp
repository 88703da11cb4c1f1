#pragma once
// Ground truth from an EuRoC/ASL sequence folder or from a single trajectory file.
#include <filesystem>
#include <optional>
#include <string>

#include "orbgpu/eval/trajectory_file.hpp"

namespace orbgpu::eval {

struct GroundTruth {
  TrajectoryFile file;  ///< The file the poses were read from.
  /// The sequence's mav0 folder when the ground truth came from a sequence folder.
  std::optional<std::filesystem::path> mav0;

  /// E.g. "EuRoC/ASL sequence (mav0/state_groundtruth_estimate0/data.csv), 2000 poses".
  std::string description() const;
};

/// `source` is a sequence folder (containing mav0/, or mav0 itself: the poses come from
/// state_groundtruth_estimate0/data.csv, else mocap0/data.csv as in TUM-VI) or a trajectory
/// file of any supported format. Throws orbgpu::io::DatasetError.
GroundTruth read_ground_truth(const std::filesystem::path& source);

/// Body <- cam0 transform (T_BS) of the sequence's cam0/sensor.yaml; throws if it is missing.
Pose read_body_from_camera(const std::filesystem::path& mav0);

/// Poses of the camera turned into poses of the body: T_WB = T_WC * inverse(T_BC).
Trajectory camera_to_body(const Trajectory& camera, const Pose& body_from_camera);

}  // namespace orbgpu::eval
