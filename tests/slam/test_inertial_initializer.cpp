#include <cmath>
#include <cstdint>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "imu_test_support.hpp"
#include "inertial_initializer.hpp"
#include "orbgpu/slam/so3.hpp"

namespace orbgpu::slam {
namespace {

using detail::InertialInitInput;
using detail::InertialInitOptions;
using detail::InertialInitResult;
using testing::AnalyticTrajectory;

constexpr std::int64_t kSecond = 1'000'000'000;

Rigid3 body_from_camera() {
  Rigid3 T_bc;
  T_bc.R = so3_exp(Eigen::Vector3d(0.02, -1.55, 0.03));
  T_bc.t = {0.05, -0.02, 0.01};
  return T_bc;
}

ImuBias true_bias(double accel_scale) {
  ImuBias b;
  b.gyro = {0.012, -0.018, 0.009};   // rad/s, about the simulator's sigma (0.01)
  b.accel = Eigen::Vector3d(0.03, -0.04, 0.02) * accel_scale;
  return b;
}

// How the keyframes are spaced and how wrong the visual map has their poses.
struct KeyframeLayout {
  std::vector<double> periods_s{0.25};  // the intervals, repeated in turn
  double position_sigma_m = 0;         // per axis, white, per keyframe
  double rotation_sigma_rad = 0;
};

// Keyframes over `span_s` of a trajectory seen in a visual world rotated by R_vw from the
// gravity-aligned one (every 0.25 s and exact unless `layout` says otherwise), with noisy 200 Hz
// IMU samples (EuRoC's noise) carrying `bias`.
struct Scenario {
  Eigen::Matrix3d R_vw = so3_exp(Eigen::Vector3d(0.4, -0.3, 1.2));
  ImuBias bias;
  std::vector<Rigid3> T_cw;
  std::vector<ImuPreintegration> preintegrations;
  std::vector<Eigen::Vector3d> v_true;  // visual world

  Scenario(const AnalyticTrajectory& traj, double start_s, double span_s, const ImuBias& b, std::uint64_t seed,
           const KeyframeLayout& layout = {})
      : bias(b) {
    const ImuNoise noise;  // 200 Hz
    std::mt19937_64 rng(seed);
    const std::int64_t t0 = static_cast<std::int64_t>(start_s * 1e9) + 1'300'000;  // off the sample grid
    std::vector<std::int64_t> times{t0};
    for (std::size_t k = 0; static_cast<double>(times.back() - t0) * 1e-9 < span_s - 1e-6; ++k)
      times.push_back(times.back() + static_cast<std::int64_t>(std::llround(layout.periods_s[k % layout.periods_s.size()] * 1e9)));
    const ImuMeasurements samples = traj.samples(t0 - 20'000'000 - 1'300'000, times.back() + 20'000'000, 5'000'000, bias, &noise, &rng);
    const Rigid3 T_bc = body_from_camera();
    std::normal_distribution<double> unit(0.0, 1.0);
    const auto noise3 = [&](double sigma) -> Eigen::Vector3d { return Eigen::Vector3d(unit(rng), unit(rng), unit(rng)) * sigma; };
    for (std::size_t k = 0; k < times.size(); ++k) {
      const testing::BodyTruth s = traj.at(static_cast<double>(times[k]) * 1e-9);
      const Rigid3 T_vb{R_vw * s.R_wb * so3_exp(noise3(layout.rotation_sigma_rad)), R_vw * s.p + noise3(layout.position_sigma_m)};
      T_cw.push_back((T_vb * T_bc).inverse());
      v_true.push_back(R_vw * s.v);
      if (k > 0) preintegrations.push_back(ImuPreintegration::from_samples(samples, times[k - 1], times[k], ImuBias{}, noise));
    }
  }

  InertialInitInput input() const {
    InertialInitInput in;
    in.T_cw = T_cw;
    for (const ImuPreintegration& p : preintegrations) in.preintegrations.push_back(&p);
    in.T_bc = body_from_camera();
    return in;
  }

  double gravity_error_deg(const InertialInitResult& r) const {
    const Eigen::Vector3d truth = R_vw * Eigen::Vector3d(0, 0, -1), estimate = r.R_wg * Eigen::Vector3d(0, 0, -1);
    return std::atan2(truth.cross(estimate).norm(), truth.dot(estimate)) * 180.0 / M_PI;
  }
  double gyro_bias_error(const InertialInitResult& r) const { return (r.bias.gyro - bias.gyro).norm() / bias.gyro.norm(); }
};

TEST(InertialInitializer, RecoversGravityAndGyroBiasWithOrbSlam3Priors) {
  // ORB-SLAM3's stereo priors hold the accel bias near 0: a small true accel bias (0.0054 m/s^2).
  const Scenario s(testing::wavy_trajectory(), 1.0, 2.5, true_bias(0.1), 7);
  const InertialInitResult r = detail::initialize_inertial(s.input());
  ASSERT_TRUE(r.success) << r.message;
  EXPECT_TRUE(r.excitation.sufficient);
  EXPECT_LT(s.gravity_error_deg(r), 0.3);
  EXPECT_LT(s.gyro_bias_error(r), 0.1);
  EXPECT_LT(r.final_cost, r.initial_cost);
  ASSERT_EQ(r.velocities.size(), s.v_true.size());
  for (std::size_t k = 0; k < r.velocities.size(); ++k) EXPECT_LT((r.velocities[k] - s.v_true[k]).norm(), 0.01) << "keyframe " << k;
}

TEST(InertialInitializer, RecoversAnAccelBiasUnderAWeakPrior) {
  // 0.054 m/s^2 of accel bias: pinned to zero it would tilt gravity by 0.3 deg.
  const Scenario s(testing::wavy_trajectory(), 1.0, 2.5, true_bias(1.0), 11);
  InertialInitOptions options;
  options.accel_prior_information = 1e2;
  options.keyframe_position_sigma_m = options.keyframe_rotation_sigma_rad = 0;  // the poses are exact here
  const InertialInitResult r = detail::initialize_inertial(s.input(), options);
  ASSERT_TRUE(r.success) << r.message;
  EXPECT_LT(s.gravity_error_deg(r), 0.3);
  EXPECT_LT(s.gyro_bias_error(r), 0.1);
  EXPECT_LT((r.bias.accel - s.bias.accel).norm(), 0.5 * s.bias.accel.norm());
}

TEST(InertialInitializer, IsDeterministic) {
  const Scenario s(testing::wavy_trajectory(), 1.0, 2.0, true_bias(0.1), 3);
  const InertialInitResult a = detail::initialize_inertial(s.input()), b = detail::initialize_inertial(s.input());
  ASSERT_TRUE(a.success);
  EXPECT_EQ(a.R_wg, b.R_wg);
  EXPECT_EQ(a.bias.gyro, b.bias.gyro);
  EXPECT_EQ(a.bias.accel, b.bias.accel);
  EXPECT_EQ(a.velocities, b.velocities);
  EXPECT_EQ(a.final_cost, b.final_cost);
}

TEST(InertialInitializer, StaticInputIsNotEnoughExcitation) {
  const Scenario s(testing::static_trajectory(), 1.0, 3.0, true_bias(1.0), 5);
  const InertialInitResult r = detail::initialize_inertial(s.input());
  EXPECT_FALSE(r.success);
  EXPECT_FALSE(r.excitation.sufficient);
  EXPECT_NE(r.excitation.reason.find("rotation"), std::string::npos) << r.excitation.reason;
  EXPECT_NE(r.message.find("not enough excitation"), std::string::npos) << r.message;
  EXPECT_TRUE(r.velocities.empty()) << "no estimate when there is no answer";
  EXPECT_LT(r.excitation.acceleration, 0.05);
}

TEST(InertialInitializer, ConstantVelocityIsNotEnoughExcitation) {
  // Translation without rotation or acceleration: the accel bias is indistinguishable from tilt.
  const Scenario s(testing::constant_velocity_trajectory(), 1.0, 3.0, true_bias(1.0), 5);
  const InertialInitResult r = detail::initialize_inertial(s.input());
  EXPECT_FALSE(r.success);
  EXPECT_NE(r.excitation.reason.find("rotation"), std::string::npos) << r.excitation.reason;
  EXPECT_LT(r.excitation.rotation_rad, 1e-6);
  EXPECT_LT(r.excitation.acceleration, 0.05);
  EXPECT_TRUE(r.velocities.empty());
}

// A fast start (the drone preset): keyframes 0.05 to 0.25 s apart whose poses the young visual
// map has wrong by 2 mm and 0.03 deg per axis. Over 0.05 s a millimetre of position reads as
// about 1 m/s^2 of acceleration; taken as exact, the poses pull the estimate away (drone seed 112
// with the wide first-frames search: an accel bias of -0.19 m/s^2 against a true -0.05, the
// residuals 6400 times their expected size).
TEST(InertialInitializer, NoisyPosesOverShortIntervalsDoNotCorruptTheEstimate) {
  KeyframeLayout layout;
  layout.periods_s = {0.05, 0.05, 0.1, 0.15, 0.25, 0.1};
  layout.position_sigma_m = 0.002;
  layout.rotation_sigma_rad = 0.0005;
  const Scenario s(testing::wavy_trajectory(), 1.0, 1.4, true_bias(1.0), 19, layout);
  InertialInitOptions options;  // ORB-SLAM3's stereo priors, the default pose sigmas
  const InertialInitResult r = detail::initialize_inertial(s.input(), options);
  ASSERT_TRUE(r.success) << r.message;
  // The tight accel prior holds the bias near zero: the tilt is then at most |ba| / g (0.3 deg).
  const double accel_error = (r.bias.accel - s.bias.accel).norm();
  EXPECT_LT(accel_error, 1.1 * s.bias.accel.norm()) << "no worse than the prior's zero";
  EXPECT_LT(s.gravity_error_deg(r), 0.3);
  EXPECT_LT(s.gyro_bias_error(r), 0.1);
  EXPECT_LT(r.normalized_cost, 3.0) << "the noise model explains the residuals";

  options.keyframe_position_sigma_m = options.keyframe_rotation_sigma_rad = 0;
  const InertialInitResult exact = detail::initialize_inertial(s.input(), options);
  ASSERT_TRUE(exact.success) << exact.message;
  EXPECT_GT(exact.normalized_cost, 100.0) << "the IMU's noise alone does not explain the residuals";
  EXPECT_GT((exact.bias.accel - s.bias.accel).norm(), accel_error);
  EXPECT_GT(s.gravity_error_deg(exact), s.gravity_error_deg(r));
}

TEST(InertialInitializer, FixedPoseCovarianceFollowsTheSigmas) {
  InertialInitOptions options;
  options.keyframe_position_sigma_m = 0.002;
  options.keyframe_rotation_sigma_rad = 0.001;
  const Matrix9d C = detail::fixed_pose_covariance(0.2, options);
  EXPECT_DOUBLE_EQ(C(0, 0), 2e-6);
  EXPECT_DOUBLE_EQ(C(4, 4), std::pow(0.001 * kGravityMagnitude * 0.2, 2));
  EXPECT_DOUBLE_EQ(C(8, 8), 2 * 4e-6 + std::pow(0.001 * 0.5 * kGravityMagnitude * 0.04, 2));
  EXPECT_EQ(C, C.transpose());
  EXPECT_EQ(C.diagonal().asDiagonal().toDenseMatrix(), C) << "independent axes";
  options.keyframe_position_sigma_m = options.keyframe_rotation_sigma_rad = 0;
  EXPECT_TRUE(detail::fixed_pose_covariance(0.2, options).isZero(0.0));
  options.keyframe_position_sigma_m = -1;
  EXPECT_THROW((void)detail::fixed_pose_covariance(0.2, options), std::invalid_argument);
  options.keyframe_position_sigma_m = std::nan("");
  EXPECT_THROW((void)detail::fixed_pose_covariance(0.2, options), std::invalid_argument);
}

TEST(InertialInitializer, TooShortInputIsNotEnoughExcitation) {
  const Scenario s(testing::wavy_trajectory(), 1.0, 0.5, true_bias(1.0), 5);
  const InertialInitResult r = detail::initialize_inertial(s.input());
  EXPECT_FALSE(r.success);
  EXPECT_NE(r.excitation.reason.find("time span"), std::string::npos) << r.excitation.reason;
  EXPECT_NEAR(r.excitation.span_s, 0.5, 1e-9);
}

TEST(InertialInitializer, MeasuresTheExcitationOfAMovingBody) {
  const Scenario s(testing::wavy_trajectory(), 1.0, 2.5, true_bias(0.1), 7);
  const detail::InertialExcitation e = detail::measure_excitation(s.input());
  EXPECT_TRUE(e.sufficient) << e.reason;
  EXPECT_EQ(e.keyframes, 11);
  EXPECT_NEAR(e.span_s, 2.5, 1e-9);
  EXPECT_GT(e.rotation_rad, 0.1);
  EXPECT_GT(e.acceleration, 0.1);
  InertialInitOptions strict;
  strict.min_acceleration = 100;
  const detail::InertialExcitation too_little = detail::measure_excitation(s.input(), strict);
  EXPECT_FALSE(too_little.sufficient);
  EXPECT_NE(too_little.reason.find("acceleration"), std::string::npos) << too_little.reason;
}

TEST(InertialInitializer, GravityAlignedTransformPutsGravityOnMinusZ) {
  const Scenario s(testing::wavy_trajectory(), 1.0, 2.5, true_bias(0.1), 7);
  const InertialInitResult r = detail::initialize_inertial(s.input());
  ASSERT_TRUE(r.success);
  const Rigid3 T_gw = detail::gravity_aligned_from_visual(r.R_wg);
  // Visual-world gravity, taken into the aligned world.
  const Eigen::Vector3d g = T_gw.R * (s.R_vw * gravity_vector());
  EXPECT_LT(std::atan2(g.head<2>().norm(), -g.z()) * 180 / M_PI, 0.3);
  EXPECT_NEAR(g.norm(), kGravityMagnitude, 1e-9);
  // The aligned body attitudes differ from the true ones by a rotation about z only.
  const Rigid3 T_bc = body_from_camera();
  const Eigen::Matrix3d R_gb = (T_gw * s.T_cw[3].inverse() * T_bc.inverse()).R;
  const testing::BodyTruth truth = testing::wavy_trajectory().at(1.0 + 0.0013 + 0.75);
  const Eigen::Vector3d z_err = R_gb.transpose() * Eigen::Vector3d::UnitZ() - truth.R_wb.transpose() * Eigen::Vector3d::UnitZ();
  EXPECT_LT(z_err.norm(), 0.3 * M_PI / 180);
}

TEST(InertialInitializer, BadInputThrows) {
  const Scenario s(testing::wavy_trajectory(), 1.0, 1.0, true_bias(1.0), 5);
  InertialInitInput in = s.input();
  in.preintegrations.pop_back();
  EXPECT_THROW((void)detail::initialize_inertial(in), std::invalid_argument);
  in = s.input();
  in.preintegrations[1] = nullptr;
  EXPECT_THROW((void)detail::initialize_inertial(in), std::invalid_argument);
  in = s.input();
  in.T_cw[2].t.x() = std::nan("");
  EXPECT_THROW((void)detail::initialize_inertial(in), std::invalid_argument);
  InertialInitInput one;
  one.T_cw.resize(1);
  EXPECT_THROW((void)detail::measure_excitation(one), std::invalid_argument);
  const ImuPreintegration empty(ImuBias{}, ImuNoise{});
  in = s.input();
  in.preintegrations[0] = &empty;
  EXPECT_THROW((void)detail::initialize_inertial(in), std::invalid_argument);
}

}  // namespace
}  // namespace orbgpu::slam
