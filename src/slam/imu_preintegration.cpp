#include "orbgpu/slam/imu_preintegration.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include "orbgpu/slam/so3.hpp"

namespace orbgpu::slam {

namespace {

bool finite(const Eigen::Vector3d& v) { return v.allFinite(); }

void check_bias(const ImuBias& b) {
  if (!finite(b.gyro) || !finite(b.accel)) throw std::invalid_argument("IMU preintegration: the bias is not finite");
}

// The nearest rotation to first order; enough to stop the drift of a product of rotations.
Eigen::Matrix3d normalize_rotation(const Eigen::Matrix3d& R) {
  return Eigen::Quaterniond(R).normalized().toRotationMatrix();
}

bool same_noise(const ImuNoise& a, const ImuNoise& b) {
  return a.rate_hz == b.rate_hz && a.gyro_noise_density == b.gyro_noise_density && a.gyro_random_walk == b.gyro_random_walk &&
         a.accel_noise_density == b.accel_noise_density && a.accel_random_walk == b.accel_random_walk;
}

// Equal up to rounding: a replay on another machine or compiler may differ in the last bits.
template <typename M>
bool replays_to(const M& stored, const M& replayed) {
  return (stored - replayed).norm() <= 1e-6 * std::max(stored.norm(), replayed.norm());
}

}  // namespace

ImuPreintegration::ImuPreintegration(const ImuBias& linearization_bias, const ImuNoise& noise, ImuIntegration scheme)
    : noise_(noise), scheme_(scheme) {
  noise.validate();
  check_bias(linearization_bias);
  report_.gap_limit_s = kGapLimitPeriods / noise.rate_hz;
  reset(linearization_bias);
}

void ImuPreintegration::reset(const ImuBias& bias) {
  bias_ = bias;
  dt_ = 0;
  dR_.setIdentity();
  dV_.setZero();
  dP_.setZero();
  JRg_.setZero();
  JVg_.setZero();
  JVa_.setZero();
  JPg_.setZero();
  JPa_.setZero();
  C_.setZero();
}

void ImuPreintegration::integrate(const Eigen::Vector3d& accel, const Eigen::Vector3d& gyro, double dt) {
  if (!finite(accel) || !finite(gyro)) throw std::invalid_argument("IMU preintegration: a measurement is not finite");
  if (!(dt > 0) || !std::isfinite(dt)) throw std::invalid_argument("IMU preintegration: the step dt must be positive and finite, got " + std::to_string(dt));
  steps_.push_back({accel, gyro, dt});
  propagate(steps_.back());
}

void ImuPreintegration::propagate(const Step& s) {
  const double dt = s.dt, dt2 = dt * dt;
  const Eigen::Vector3d acc = s.accel - bias_.accel;
  const Eigen::Matrix3d acc_hat = skew(acc);
  const Eigen::Vector3d phi = (s.gyro - bias_.gyro) * dt;
  const Eigen::Matrix3d step_R = so3_exp(phi);
  const Eigen::Matrix3d step_Jr = right_jacobian(phi);

  // The rotation that turns this step's specific force into the interval's start frame: the
  // step's start (ORB-SLAM3), or its middle. J_force: its bias Jacobian (right perturbation).
  Eigen::Matrix3d R_force = dR_, J_force = JRg_;
  Eigen::Matrix3d half_R = Eigen::Matrix3d::Identity(), half_Jr = Eigen::Matrix3d::Zero();
  const bool mid = scheme_ == ImuIntegration::MidRotation;
  if (mid) {
    half_R = so3_exp(0.5 * phi);
    half_Jr = right_jacobian(0.5 * phi);
    R_force = dR_ * half_R;
    J_force = half_R.transpose() * JRg_ - half_Jr * (0.5 * dt);
  }

  // Position first: it uses the velocity at the start of the step.
  dP_ += dV_ * dt + 0.5 * R_force * acc * dt2;
  dV_ += R_force * acc * dt;

  // Error-state transition A and noise input B (rotation, velocity, position) of this step.
  Matrix9d A = Matrix9d::Identity();
  Eigen::Matrix<double, 9, 6> B = Eigen::Matrix<double, 9, 6>::Zero();
  const Eigen::Matrix3d force_hat = R_force * acc_hat;
  A.block<3, 3>(0, 0) = step_R.transpose();
  A.block<3, 3>(3, 0) = mid ? Eigen::Matrix3d(-force_hat * half_R.transpose() * dt) : Eigen::Matrix3d(-force_hat * dt);
  A.block<3, 3>(6, 0) = mid ? Eigen::Matrix3d(-0.5 * force_hat * half_R.transpose() * dt2) : Eigen::Matrix3d(-0.5 * force_hat * dt2);
  A.block<3, 3>(6, 3) = Eigen::Matrix3d::Identity() * dt;
  B.block<3, 3>(0, 0) = step_Jr * dt;
  if (mid) {
    // The gyro noise also turns the mid rotation.
    B.block<3, 3>(3, 0) = -force_hat * half_Jr * (0.5 * dt2);
    B.block<3, 3>(6, 0) = -0.5 * force_hat * half_Jr * (0.5 * dt2 * dt);
  }
  B.block<3, 3>(3, 3) = R_force * dt;
  B.block<3, 3>(6, 3) = 0.5 * R_force * dt2;

  // Bias Jacobians of position and velocity.
  JPa_ += JVa_ * dt - 0.5 * R_force * dt2;
  JPg_ += JVg_ * dt - 0.5 * force_hat * J_force * dt2;
  JVa_ -= R_force * dt;
  JVg_ -= force_hat * J_force * dt;

  dR_ = normalize_rotation(dR_ * step_R);

  Eigen::Matrix<double, 6, 1> measurement_var;
  const double g2 = noise_.gyro_sigma() * noise_.gyro_sigma(), a2 = noise_.accel_sigma() * noise_.accel_sigma();
  measurement_var << g2, g2, g2, a2, a2, a2;
  const Matrix9d C9 = C_.topLeftCorner<9, 9>();
  C_.topLeftCorner<9, 9>() = A * C9 * A.transpose() + B * measurement_var.asDiagonal() * B.transpose();
  const double gw2 = noise_.gyro_random_walk * noise_.gyro_random_walk * dt;
  const double aw2 = noise_.accel_random_walk * noise_.accel_random_walk * dt;
  for (int k = 9; k < 12; ++k) C_(k, k) += gw2;
  for (int k = 12; k < 15; ++k) C_(k, k) += aw2;

  JRg_ = step_R.transpose() * JRg_ - step_Jr * dt;
  dt_ += dt;
}

ImuPreintegration ImuPreintegration::from_samples(const ImuMeasurements& samples, std::int64_t t0_ns, std::int64_t t1_ns,
                                                  const ImuBias& linearization_bias, const ImuNoise& noise, ImuIntegration scheme) {
  ImuPreintegration out(linearization_bias, noise, scheme);
  if (t1_ns <= t0_ns)
    throw std::invalid_argument("IMU preintegration: the interval end " + std::to_string(t1_ns) + " ns is not after its start " + std::to_string(t0_ns) + " ns");
  for (std::size_t i = 0; i < samples.size(); ++i) {
    if (!finite(samples[i].gyro) || !finite(samples[i].accel))
      throw std::invalid_argument("IMU preintegration: sample " + std::to_string(i) + " (t = " + std::to_string(samples[i].timestamp_ns) + " ns) is not finite");
    if (i > 0 && samples[i].timestamp_ns <= samples[i - 1].timestamp_ns)
      throw std::invalid_argument("IMU preintegration: timestamps out of order: sample " + std::to_string(i) + " at " + std::to_string(samples[i].timestamp_ns) +
                                  " ns does not follow " + std::to_string(samples[i - 1].timestamp_ns) + " ns");
  }
  const auto by_time = [](const ImuMeasurement& m, std::int64_t t) { return m.timestamp_ns < t; };
  // last: the first sample at or after t1; first: the last sample at or before t0.
  const auto last_it = std::lower_bound(samples.begin(), samples.end(), t1_ns, by_time);
  const auto after_t0 = std::upper_bound(samples.begin(), samples.end(), t0_ns, [](std::int64_t t, const ImuMeasurement& m) { return t < m.timestamp_ns; });
  if (after_t0 == samples.begin() || last_it == samples.end())
    throw std::invalid_argument("IMU preintegration: the samples (" + (samples.empty() ? std::string("none") :
                                std::to_string(samples.front().timestamp_ns) + " .. " + std::to_string(samples.back().timestamp_ns) + " ns") +
                                ") do not cover the interval " + std::to_string(t0_ns) + " .. " + std::to_string(t1_ns) + " ns");
  const std::size_t first = static_cast<std::size_t>(after_t0 - samples.begin()) - 1;
  const std::size_t last = static_cast<std::size_t>(last_it - samples.begin());

  struct Knot {
    std::int64_t t;
    Eigen::Vector3d accel, gyro;
  };
  const auto interpolate = [&](std::size_t a, std::int64_t t) {
    const ImuMeasurement& ma = samples[a];
    const ImuMeasurement& mb = samples[a + 1];
    const double f = static_cast<double>(t - ma.timestamp_ns) / static_cast<double>(mb.timestamp_ns - ma.timestamp_ns);
    return Knot{t, ma.accel + (mb.accel - ma.accel) * f, ma.gyro + (mb.gyro - ma.gyro) * f};
  };
  std::vector<Knot> knots;
  knots.reserve(last - first + 1);
  knots.push_back(interpolate(first, t0_ns));
  for (std::size_t i = first + 1; i < last; ++i) knots.push_back({samples[i].timestamp_ns, samples[i].accel, samples[i].gyro});
  knots.push_back(interpolate(last - 1, t1_ns));

  for (std::size_t k = 0; k + 1 < knots.size(); ++k) {
    const double dt = static_cast<double>(knots[k + 1].t - knots[k].t) * 1e-9;
    out.integrate(0.5 * (knots[k].accel + knots[k + 1].accel), 0.5 * (knots[k].gyro + knots[k + 1].gyro), dt);
  }
  out.report_.samples_inside = static_cast<int>(last - first - 1);
  for (std::size_t i = first; i < last; ++i)
    out.report_.largest_gap_s = std::max(out.report_.largest_gap_s, static_cast<double>(samples[i + 1].timestamp_ns - samples[i].timestamp_ns) * 1e-9);
  return out;
}

Eigen::Matrix3d ImuPreintegration::delta_rotation(const ImuBias& bias) const {
  return normalize_rotation(dR_ * so3_exp(JRg_ * (bias.gyro - bias_.gyro)));
}

Eigen::Vector3d ImuPreintegration::delta_velocity(const ImuBias& bias) const {
  return dV_ + JVg_ * (bias.gyro - bias_.gyro) + JVa_ * (bias.accel - bias_.accel);
}

Eigen::Vector3d ImuPreintegration::delta_position(const ImuBias& bias) const {
  return dP_ + JPg_ * (bias.gyro - bias_.gyro) + JPa_ * (bias.accel - bias_.accel);
}

Matrix9d ImuPreintegration::information() const {
  if (empty()) throw std::logic_error("IMU preintegration: no measurement integrated, the information is undefined");
  const Matrix9d C = 0.5 * (C_.topLeftCorner<9, 9>() + C_.topLeftCorner<9, 9>().transpose());
  const Eigen::SelfAdjointEigenSolver<Matrix9d> eig(C);
  // Directions without noise (an interval of one step leaves position and velocity coupled)
  // carry no information rather than an infinite one.
  const double floor = eig.eigenvalues().maxCoeff() * 1e-12;
  Eigen::Matrix<double, 9, 1> inv = Eigen::Matrix<double, 9, 1>::Zero();
  for (int k = 0; k < 9; ++k)
    if (eig.eigenvalues()(k) > floor) inv(k) = 1.0 / eig.eigenvalues()(k);
  const Matrix9d info = eig.eigenvectors() * inv.asDiagonal() * eig.eigenvectors().transpose();
  return 0.5 * (info + info.transpose());
}

bool ImuPreintegration::needs_reintegration(const ImuBias& bias) const {
  return (bias.gyro - bias_.gyro).norm() > kGyroBiasReintegration || (bias.accel - bias_.accel).norm() > kAccelBiasReintegration;
}

void ImuPreintegration::reintegrate(const ImuBias& new_bias) {
  check_bias(new_bias);
  reset(new_bias);
  for (const Step& s : steps_) propagate(s);
}

void ImuPreintegration::append(const ImuPreintegration& next) {
  if (!same_noise(noise_, next.noise_)) throw std::invalid_argument("IMU preintegration: append of an interval with a different noise model");
  if (scheme_ != next.scheme_) throw std::invalid_argument("IMU preintegration: append of an interval with a different integration scheme");
  const std::vector<Step> more = next.steps_;  // `next` may be *this
  const ImuBias bias = next.bias_;
  report_.samples_inside += next.report_.samples_inside;
  report_.largest_gap_s = std::max(report_.largest_gap_s, next.report_.largest_gap_s);
  if (bias.gyro == bias_.gyro && bias.accel == bias_.accel) {
    // The same linearization: continuing gives the bits a replay from the start would give.
    for (const Step& s : more) {
      steps_.push_back(s);
      propagate(s);
    }
    return;
  }
  steps_.insert(steps_.end(), more.begin(), more.end());
  reintegrate(bias);
}

NavState ImuPreintegration::predict(const NavState& start) const {
  const Eigen::Vector3d g = gravity_vector();
  NavState end;
  end.R_wb = normalize_rotation(start.R_wb * delta_rotation(start.bias));
  end.v_wb = start.v_wb + g * dt_ + start.R_wb * delta_velocity(start.bias);
  end.p_wb = start.p_wb + start.v_wb * dt_ + 0.5 * g * dt_ * dt_ + start.R_wb * delta_position(start.bias);
  end.bias = start.bias;
  return end;
}

ImuPreintegration::Stored ImuPreintegration::stored() const {
  return {bias_, noise_, scheme_, report_.samples_inside, report_.largest_gap_s, steps_, dt_,
          dR_, JRg_, JVg_, JVa_, JPg_, JPa_, dV_, dP_, C_};
}

ImuPreintegration ImuPreintegration::restore(const Stored& s) {
  if (s.scheme != ImuIntegration::OrbSlam3 && s.scheme != ImuIntegration::MidRotation)
    throw std::invalid_argument("IMU preintegration: unknown integration scheme");
  if (s.samples_inside < 0) throw std::invalid_argument("IMU preintegration: a negative sample count");
  if (!(s.largest_gap_s >= 0) || !std::isfinite(s.largest_gap_s))
    throw std::invalid_argument("IMU preintegration: the largest gap is not a finite duration");
  ImuPreintegration out(s.bias, s.noise, s.scheme);
  for (const Step& step : s.steps) out.integrate(step.accel, step.gyro, step.dt);
  const auto check = [](bool same, const char* what) {
    if (!same) throw std::invalid_argument(std::string("IMU preintegration: the stored ") + what + " is not what its steps integrate to");
  };
  check(std::isfinite(s.dt) && std::abs(s.dt - out.dt_) <= 1e-6 * std::max(std::abs(s.dt), out.dt_), "interval length");
  check(replays_to(s.dR, out.dR_), "rotation delta");
  check(replays_to(s.dV, out.dV_), "velocity delta");
  check(replays_to(s.dP, out.dP_), "position delta");
  check(replays_to(s.JRg, out.JRg_) && replays_to(s.JVg, out.JVg_) && replays_to(s.JVa, out.JVa_) &&
            replays_to(s.JPg, out.JPg_) && replays_to(s.JPa, out.JPa_),
        "bias Jacobian");
  check(replays_to(s.C, out.C_), "covariance");
  // The stored bits, so that a loaded interval is the saved one exactly.
  out.dt_ = s.dt;
  out.dR_ = s.dR;
  out.dV_ = s.dV;
  out.dP_ = s.dP;
  out.JRg_ = s.JRg;
  out.JVg_ = s.JVg;
  out.JVa_ = s.JVa;
  out.JPg_ = s.JPg;
  out.JPa_ = s.JPa;
  out.C_ = s.C;
  out.report_.samples_inside = s.samples_inside;
  out.report_.largest_gap_s = s.largest_gap_s;
  return out;
}

}  // namespace orbgpu::slam
