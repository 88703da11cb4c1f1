#pragma once
// IMU preintegration on the manifold between two frames (Forster et al., T-RO 2017), as
// ORB-SLAM3's IMU::Preintegrated: the deltas dR, dV, dP at a linearization bias, their
// first-order bias Jacobians and the covariance of the noise, propagated step by step.
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "orbgpu/slam/imu_types.hpp"

namespace orbgpu::slam {

using Matrix9d = Eigen::Matrix<double, 9, 9>;
using Matrix15d = Eigen::Matrix<double, 15, 15>;

// How a step's specific force is rotated into the interval's start frame.
enum class ImuIntegration {
  // With the rotation at the step's start, as ORB-SLAM3: first order in dt, about |w| dt / 2 of
  // dV and dP relative (docs/slam.md gives measured figures).
  OrbSlam3,
  // With the rotation at the step's middle, dR Exp(phi / 2): second order in dt.
  MidRotation,
};

// How well the IMU stream covered an interval given to ImuPreintegration::from_samples.
struct ImuIntervalReport {
  int samples_inside = 0;       // samples strictly inside (t0, t1)
  double largest_gap_s = 0;     // the longest integration step
  double gap_limit_s = 0;       // the stated limit (ImuPreintegration::kGapLimitPeriods periods)
  // A step longer than the limit: a dropped stretch of samples, or an IMU slower than the camera.
  bool gap_exceeded() const { return largest_gap_s > gap_limit_s; }
  // The interval rests on fewer measurements than it should: a gap, or no sample inside (one
  // interpolated step). The result is still usable, with less information.
  bool degraded() const { return gap_exceeded() || samples_inside == 0; }
};

class ImuPreintegration {
 public:
  // One integration step: the measurements averaged over it (body frame) and its length.
  struct Step {
    Eigen::Vector3d accel, gyro;
    double dt;
  };
  // Everything a preintegration holds, as plain data (map files store it): the steps, which a
  // re-integration replays, and the deltas, Jacobians and covariance at the linearization bias.
  struct Stored {
    ImuBias bias;
    ImuNoise noise;
    ImuIntegration scheme = ImuIntegration::OrbSlam3;
    int samples_inside = 0;
    double largest_gap_s = 0;
    std::vector<Step> steps;
    double dt = 0;
    Eigen::Matrix3d dR, JRg, JVg, JVa, JPg, JPa;
    Eigen::Vector3d dV, dP;
    Matrix15d C;
  };
  // A step longer than this many nominal sample periods (1 / ImuNoise::rate_hz) is reported.
  static constexpr double kGapLimitPeriods = 2.5;
  // needs_reintegration: the bias moved from the linearization bias by more than this. The
  // first-order gyro update neglects about (|d bg| dt)^2 / 2 of rotation: 1.25e-5 rad over 0.5 s
  // at 0.01 rad/s, ten times below the gyro noise of such an interval. dV and dP are linear in the
  // accel bias; its threshold bounds the mixed term and the drift of the covariance's Jacobians.
  static constexpr double kGyroBiasReintegration = 0.01;  // rad/s
  static constexpr double kAccelBiasReintegration = 0.2;  // m/s^2

  // Throws std::invalid_argument for a non-finite bias or an invalid noise (ImuNoise::validate).
  ImuPreintegration(const ImuBias& linearization_bias, const ImuNoise& noise, ImuIntegration scheme = ImuIntegration::OrbSlam3);

  // Integrates one step of `dt` seconds with measurements already averaged over it (body frame).
  // Throws std::invalid_argument for a non-finite measurement or dt not positive and finite.
  void integrate(const Eigen::Vector3d& accel, const Eigen::Vector3d& gyro, double dt);

  // The interval [t0_ns, t1_ns] of a sorted IMU stream, as ORB-SLAM3's Tracking::PreintegrateIMU:
  // each step averages two consecutive samples; at t0 and t1 the stream is interpolated linearly
  // between the samples around them (the last sample at or before t0 and the first at or after t1
  // must exist). Throws std::invalid_argument when t1 <= t0, the timestamps are not strictly
  // increasing, a measurement is not finite, or the samples do not cover the interval. Gaps are
  // not errors: they are reported in report().
  static ImuPreintegration from_samples(const ImuMeasurements& samples, std::int64_t t0_ns, std::int64_t t1_ns,
                                        const ImuBias& linearization_bias, const ImuNoise& noise,
                                        ImuIntegration scheme = ImuIntegration::OrbSlam3);

  double dt() const { return dt_; }
  const ImuBias& linearization_bias() const { return bias_; }
  const ImuNoise& noise() const { return noise_; }
  ImuIntegration scheme() const { return scheme_; }
  const ImuIntervalReport& report() const { return report_; }
  bool empty() const { return steps_.empty(); }

  // The deltas at the linearization bias.
  const Eigen::Matrix3d& delta_rotation() const { return dR_; }
  const Eigen::Vector3d& delta_velocity() const { return dV_; }
  const Eigen::Vector3d& delta_position() const { return dP_; }
  // The deltas at `bias`, first-order updated from the linearization bias (Forster eq. 44).
  Eigen::Matrix3d delta_rotation(const ImuBias& bias) const;
  Eigen::Vector3d delta_velocity(const ImuBias& bias) const;
  Eigen::Vector3d delta_position(const ImuBias& bias) const;

  // Bias Jacobians: d(dR) = Exp(JRg dbg), d(dV) = JVg dbg + JVa dba, d(dP) = JPg dbg + JPa dba.
  const Eigen::Matrix3d& JRg() const { return JRg_; }
  const Eigen::Matrix3d& JVg() const { return JVg_; }
  const Eigen::Matrix3d& JVa() const { return JVa_; }
  const Eigen::Matrix3d& JPg() const { return JPg_; }
  const Eigen::Matrix3d& JPa() const { return JPa_; }

  // Order: rotation, velocity, position, gyro bias, accel bias. The deltas' 9x9 block is
  // propagated with the discrete noise sigma^2 = density^2 * rate of each averaged measurement;
  // the biases' block accumulates walk^2 * dt (the random walk over the interval).
  const Matrix15d& covariance() const { return C_; }
  // The inverse of the deltas' 9x9 covariance, symmetrized. Throws std::logic_error if empty().
  Matrix9d information() const;

  // True when `bias` is further from the linearization bias than the thresholds above.
  bool needs_reintegration(const ImuBias& bias) const;
  // Replays the stored steps linearized at `new_bias` (ORB-SLAM3's SetNewBias + Reintegrate).
  void reintegrate(const ImuBias& new_bias);
  // Extends this interval by the next one (`next` starts where this ends): the steps of both
  // replayed at next's linearization bias, the more recent estimate, as ORB-SLAM3's
  // MergePrevious. Throws std::invalid_argument when the noise models or schemes differ.
  void append(const ImuPreintegration& next);

  // The state at the end of the interval from `start` (world gravity (0, 0, -9.81)), with the
  // deltas first-order updated to start's bias; the bias is carried over.
  NavState predict(const NavState& start) const;

  const std::vector<Step>& steps() const { return steps_; }
  Stored stored() const;
  // The preintegration `s` describes, with its stored values kept bit for bit. Throws
  // std::invalid_argument naming what is wrong when the noise, the bias or a step is invalid, a
  // count is negative, or the stored deltas, Jacobians or covariance are not those its steps
  // integrate to (beyond rounding: 1e-6 relative).
  static ImuPreintegration restore(const Stored& s);

 private:
  void reset(const ImuBias& bias);
  void propagate(const Step& s);

  ImuBias bias_;
  ImuNoise noise_;
  ImuIntegration scheme_;
  ImuIntervalReport report_;
  std::vector<Step> steps_;
  double dt_ = 0;
  Eigen::Matrix3d dR_, JRg_, JVg_, JVa_, JPg_, JPa_;
  Eigen::Vector3d dV_, dP_;
  Matrix15d C_;
};

// World gravity of the gravity-aligned frame: (0, 0, -kGravityMagnitude).
inline Eigen::Vector3d gravity_vector() { return {0.0, 0.0, -kGravityMagnitude}; }

}  // namespace orbgpu::slam
