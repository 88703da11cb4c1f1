#pragma once
// Smooth analytic body trajectories (positions and Euler angles are sums of sinusoids),
// so velocities, accelerations and angular rates are exact.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace orbgpu::synth {

struct Sinusoid {
  double amplitude = 0;
  double angular_frequency = 0;  ///< rad/s
  double phase = 0;
};

/// offset + rate * t + sum of amplitude * sin(angular_frequency * t + phase).
class SmoothSignal {
 public:
  SmoothSignal() = default;
  SmoothSignal(double offset, double rate, std::vector<Sinusoid> terms);

  double value(double t) const;
  double first_derivative(double t) const;
  double second_derivative(double t) const;
  /// Upper bound of |value(t) - offset - rate * t|.
  double max_excursion() const;

 private:
  double offset_ = 0;
  double rate_ = 0;
  std::vector<Sinusoid> terms_;
};

/// Kinematic state of the body (IMU) frame B in the world frame R (z up).
struct BodyState {
  Eigen::Vector3d position;          ///< p_RB
  Eigen::Vector3d velocity;          ///< in R
  Eigen::Vector3d acceleration;      ///< in R
  Eigen::Matrix3d rotation;          ///< R_RB
  Eigen::Vector3d angular_velocity;  ///< of B w.r.t. R, in B
};

/// Position signals x, y, z and attitude R_RB = Rz(yaw) Ry(pitch) Rx(roll).
class Trajectory {
 public:
  Trajectory(std::array<SmoothSignal, 3> position, SmoothSignal yaw, SmoothSignal pitch,
             SmoothSignal roll);
  BodyState state(double t) const;

 private:
  std::array<SmoothSignal, 3> position_;
  SmoothSignal yaw_, pitch_, roll_;
};

enum class Preset { handheld, drone, loop };

/// Throws std::invalid_argument for an unknown name.
Preset parse_preset(const std::string& name);
std::string preset_name(Preset preset);
/// "handheld, drone, loop"
std::string preset_names();

/// A seeded trajectory that keeps the body in the free centre of the room (see scene.hpp).
/// `loop` is periodic over `duration_s`, so it ends exactly where it started.
Trajectory make_trajectory(Preset preset, double duration_s, std::uint64_t seed);

}  // namespace orbgpu::synth
