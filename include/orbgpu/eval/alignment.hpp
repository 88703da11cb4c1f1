#pragma once
// Least-squares alignment of an estimate to the ground truth (Umeyama 1991).
#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "orbgpu/eval/trajectory.hpp"

namespace orbgpu::eval {

enum class AlignmentKind { none, se3, sim3 };

std::string to_string(AlignmentKind kind);
/// Parses "none", "se3" or "sim3"; throws std::invalid_argument otherwise.
AlignmentKind parse_alignment(const std::string& text);

/// x -> scale * rotation * x + translation.
struct Similarity {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  double scale = 1.0;

  /// The pose moved into the ground truth frame: positions transformed, orientations rotated.
  Pose apply(const Pose& pose) const;
};

/// The similarity (or rigid transform when !with_scale) minimising
/// sum |target_i - T(source_i)|^2. Throws std::invalid_argument for fewer than 3 points or
/// collinear source/target points.
Similarity umeyama(const std::vector<Eigen::Vector3d>& source,
                   const std::vector<Eigen::Vector3d>& target, bool with_scale);

/// Aligns `estimate` to `ground_truth` (paired poses) using their first `first_n` positions
/// (0: all). AlignmentKind::none gives the identity.
Similarity align(const Trajectory& ground_truth, const Trajectory& estimate, AlignmentKind kind,
                 std::size_t first_n = 0);

/// Every pose of `trajectory` moved by `transform`.
Trajectory transformed(const Trajectory& trajectory, const Similarity& transform);

}  // namespace orbgpu::eval
