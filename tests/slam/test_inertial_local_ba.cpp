// Local BA with the inertial chain (InertialBaTerms) on the loop preset's hard case: a body
// turning at a constant yaw rate, where a horizontal gyro-bias error and an accelerometer-bias
// error of g / yaw rate times it explain the IMU alike, so the window alone cannot pin the biases;
// and the IMU initialization's refinement on a map that such a window bent (InertialMapping).
#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "imu_test_support.hpp"
#include "inertial_ba_terms.hpp"
#include "inertial_mapping.hpp"
#include "orbgpu/slam/imu_preintegration.hpp"
#include "orbgpu/slam/local_bundle_adjustment.hpp"
#include "orbgpu/slam/local_mapper.hpp"
#include "orbgpu/slam/map.hpp"
#include "orbgpu/slam/map_point.hpp"
#include "slam_test_support.hpp"

namespace orbgpu::slam {
namespace {

constexpr double kYawRate = 0.4;      // rad/s (the loop preset turns at 0.3-0.45)
constexpr double kRadius = 2.0;       // m
constexpr double kKeyframeStep = 0.5;  // s

// Keyframes on a circle at a constant yaw rate, each with its navigation state and the IMU
// preintegrated from the previous one (noisy samples of the true bias), seeing points on a
// surrounding wall with pixel noise.
struct TurnScene {
  Map map;
  std::vector<KeyFrame*> kfs;
  ImuBias true_bias;
};

testing::AnalyticTrajectory constant_turn() {
  testing::AnalyticTrajectory t;
  t.position[0] = {0.0, {{kRadius, kYawRate, M_PI / 2}}};
  t.position[1] = {0.0, {{kRadius, kYawRate, 0.0}}};
  t.position[2] = {1.5, {}};
  t.yaw = {M_PI, {}, kYawRate};  // looking along the circle's tangent, into the turn's outside wall
  t.pitch = {0.0, {}};
  t.roll = {0.0, {}};
  return t;
}

std::shared_ptr<const FrameContext> inertial_context() {
  FrameContext c = *testing::make_context();
  // Camera z along body x (forward), camera x along -body y, camera y along -body z.
  Eigen::Matrix3d R_bc;
  R_bc << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  c.imu.T_bc = {R_bc, Eigen::Vector3d(0.05, 0.0, 0.0)};
  c.has_imu = true;
  return std::make_shared<const FrameContext>(c);
}

// visual_tilt: the keyframes' attitudes are off by it; with `seen_from_truth` the points are seen
// from the true poses (a map whose poses were bent away from what vision sees), else from the
// tilted ones (vision agrees with the tilt).
void build_scene(TurnScene& s, const testing::AnalyticTrajectory& traj, int keyframes, unsigned seed, const Eigen::Vector3d& visual_tilt,
                 bool seen_from_truth = false) {
  std::mt19937 rng(seed);
  std::mt19937_64 imu_rng(seed);
  const auto ctx = inertial_context();
  s.true_bias = {Eigen::Vector3d(0.008, -0.006, 0.004), Eigen::Vector3d(0.04, -0.03, 0.02)};
  std::vector<testing::ObservedPoint> wall;
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), height(0.0, 3.0), radius(5.0, 7.0);
  std::uniform_int_distribution<int> octave(0, 2);
  for (int i = 0; i < 1500; ++i) {
    const double a = angle(rng), r = radius(rng);
    wall.push_back({{r * std::cos(a), r * std::sin(a), height(rng)}, testing::random_descriptor(rng), octave(rng), 0});
  }
  const std::int64_t step_ns = static_cast<std::int64_t>(kKeyframeStep * 1e9);
  const ImuMeasurements samples = traj.samples(0, step_ns * keyframes, 5'000'000, s.true_bias, &ctx->imu.noise, &imu_rng);
  std::vector<MapPoint*> points(wall.size(), nullptr);
  for (int k = 0; k < keyframes; ++k) {
    const std::int64_t t_ns = step_ns * k;
    const testing::BodyTruth truth = traj.at(static_cast<double>(t_ns) * 1e-9);
    const Rigid3 T_wb{truth.R_wb * so3_exp(visual_tilt), truth.p};
    const Rigid3 T_cw = (T_wb * ctx->imu.T_bc).inverse();
    const Rigid3 T_cw_seen = seen_from_truth ? (Rigid3{truth.R_wb, truth.p} * ctx->imu.T_bc).inverse() : T_cw;
    std::vector<int> index_of;
    Frame f(static_cast<std::uint64_t>(k), t_ns, ctx, testing::observe(wall, T_cw_seen, *ctx, seen_from_truth ? 0.2 : 1.0, rng, index_of, 6.0));
    f.T_cw = T_cw;
    KeyFrame* kf = s.map.create_keyframe(f);
    kf->is_root = k == 0;
    kf->has_nav = true;
    kf->nav.v_wb = truth.v;
    kf->nav.bias = s.true_bias;
    set_body_pose(kf->nav, kf->T_cw, ctx->imu.T_bc);
    if (k > 0) {
      kf->previous = s.kfs.back();
      kf->imu_from_previous = std::make_shared<ImuPreintegration>(
          ImuPreintegration::from_samples(samples, t_ns - step_ns, t_ns, s.true_bias, ctx->imu.noise));
    }
    s.kfs.push_back(kf);
    for (std::size_t i = 0; i < wall.size(); ++i) {
      if (index_of[i] < 0) continue;
      if (!points[i]) {
        points[i] = s.map.create_point(wall[i].position, kf, wall[i].descriptor);
        s.map.add(points[i]);
      }
      points[i]->add_observation(kf, index_of[i]);
      kf->add_point(points[i], index_of[i]);
    }
  }
  for (MapPoint* p : s.map.points()) p->update_normal_and_depth(ctx->scales);
  for (KeyFrame* kf : s.kfs) {
    kf->update_connections();
    s.map.add(kf);
  }
}

struct WindowSize {
  int optimized, fixed;
};

void build_turn_scene(TurnScene& s, int keyframes, unsigned seed, const Eigen::Vector3d& visual_tilt) {
  build_scene(s, constant_turn(), keyframes, seed, visual_tilt);
}

// Local inertial BA around the last keyframe, as the local mapper runs it.
void solve_window(TurnScene& s, int window, bool hold_root_gyro_bias) {
  LocalBundleAdjustment ba(s.kfs.back(), window);
  // The window reaches back to the root, as in the seconds after the IMU initialization.
  ASSERT_EQ(ba.optimized_keyframes(), static_cast<int>(s.kfs.size()));
  ba.add_terms(std::make_unique<detail::InertialBaTerms>(ba.keyframes(), ba.optimized_keyframes(), s.kfs.back()->ctx->imu.T_bc,
                                                         hold_root_gyro_bias));
  ba.solve();
  ba.apply(s.kfs.back()->ctx->scales);
}

double worst_gyro_bias_error(const TurnScene& s, const Eigen::Vector3d& reference) {
  double worst = 0;
  for (const KeyFrame* kf : s.kfs) worst = std::max(worst, (kf->nav.bias.gyro - reference).norm());
  return worst;
}

// Visual poses tilted by a constant 3.75 mrad about the body's horizontal y axis (how the
// poses bend under a constant turn): with its biases free, the window explains the tilt by a
// gyro-bias error of tilt * yaw rate = 1.5 mrad/s (the loop preset's 2.4-3.6 mrad/s within 3 s
// of the initialization); with the root's gyro bias held, the chain stays at the estimate.
TEST(InertialLocalBa, TheRootsGyroBiasHoldsTheChainUnderAConstantTurn) {
  const Eigen::Vector3d tilt(0, 1.5e-3 / kYawRate, 0);
  TurnScene free_scene;
  build_turn_scene(free_scene, 8, 1, tilt);
  solve_window(free_scene, 10, false);
  EXPECT_GT(worst_gyro_bias_error(free_scene, free_scene.true_bias.gyro), 1e-3);

  TurnScene held;
  build_turn_scene(held, 8, 1, tilt);
  const ImuBias root_bias = held.kfs.front()->nav.bias;
  solve_window(held, 10, true);
  EXPECT_EQ(held.kfs.front()->nav.bias.gyro, root_bias.gyro);
  EXPECT_NE(held.kfs.front()->nav.bias.accel, root_bias.accel);  // the root's accel bias stays free
  // Within the random walk over the window's 3.5 s (1.9e-5 rad/s/sqrt(s): 4e-5) plus the noise.
  EXPECT_LT(worst_gyro_bias_error(held, root_bias.gyro), 1e-4);
}

// Turning about several axes (a handheld motion) the IMU tells the two biases apart, and the
// window's estimate of the root's gyro bias is kept free (holding it cost the drone preset).
TEST(InertialLocalBa, TheRootsGyroBiasStaysFreeWhereTheWindowTurnsAboutSeveralAxes) {
  TurnScene s;
  build_scene(s, testing::wavy_trajectory(), 8, 2, Eigen::Vector3d(0, 1.5e-3 / kYawRate, 0));
  const ImuBias root_bias = s.kfs.front()->nav.bias;
  solve_window(s, 10, true);
  EXPECT_NE(s.kfs.front()->nav.bias.gyro, root_bias.gyro);
}

// Turning about the vertical only, but at a rate that swings back and forth (handheld seed 111:
// the axis within 12 deg of vertical, yet the rate varies): the attitude error of a horizontal
// gyro-bias error no longer circles at a fixed radius, the IMU tells the biases apart, and the
// root's gyro bias stays free. The one-axis test held it here (handheld 111 0.18 -> 0.23 cm).
TEST(InertialLocalBa, TheRootsGyroBiasStaysFreeWhereTheWindowTurnsAboutOneAxisAtAVaryingRate) {
  testing::AnalyticTrajectory swing = constant_turn();
  swing.yaw = {M_PI, {{0.6, 1.2, 0.3}}};  // yaw rate between -0.72 and 0.72 rad/s
  swing.position[0] = {0.0, {{0.3, 1.2, 0.3}}};
  swing.position[1] = {0.0, {{0.2, 0.9, 1.0}}};
  TurnScene s;
  build_scene(s, swing, 8, 3, Eigen::Vector3d(0, 1.5e-3 / kYawRate, 0));
  const ImuBias root_bias = s.kfs.front()->nav.bias;
  solve_window(s, 10, true);
  EXPECT_NE(s.kfs.front()->nav.bias.gyro, root_bias.gyro);
}

// The steady-turn test on 0.5 s intervals: the loop's constant turn passes, a swinging yaw rate
// (one axis) and a handheld motion (several axes) do not.
bool turns_steadily(const testing::AnalyticTrajectory& traj) {
  std::mt19937_64 rng(9);
  const ImuNoise noise;
  const ImuMeasurements samples = traj.samples(0, 6'000'000'000, 5'000'000, ImuBias{}, &noise, &rng);
  std::vector<ImuPreintegration> intervals;
  for (std::int64_t t = 0; t < 5'500'000'000; t += 500'000'000)
    intervals.push_back(ImuPreintegration::from_samples(samples, t, t + 500'000'000, ImuBias{}, noise));
  std::vector<const ImuPreintegration*> pointers;
  for (const ImuPreintegration& p : intervals) pointers.push_back(&p);
  return detail::InertialBaTerms::turns_steadily(pointers);
}

TEST(InertialLocalBa, TheSteadyTurnTestTellsTheLoopFromAHandheldMotion) {
  EXPECT_TRUE(turns_steadily(constant_turn()));
  testing::AnalyticTrajectory swing = constant_turn();
  swing.yaw = {M_PI, {{0.6, 1.2, 0.3}}};
  EXPECT_FALSE(turns_steadily(swing));
  EXPECT_FALSE(turns_steadily(testing::wavy_trajectory()));
  EXPECT_FALSE(detail::InertialBaTerms::turns_steadily({})) << "no interval, no turn";
}

// The IMU initialization's refinement on a map that inertial BA bent to a gyro-bias error: the
// keyframe attitudes tilted by 3.75 mrad about the body's horizontal y axis under the constant
// turn (a gyro-bias error of 1.5 mrad/s) and every keyframe carrying that error, while the
// points are where vision sees them. Fitted to the bent poses, the refinement confirms the
// error; after the visual-only global BA it finds the true bias.
// The points are seen with 0.2 px of noise, so that vision alone pins the relative attitudes well
// below the bend.
double refined_gyro_bias_relative_error(int visual_ba_iterations) {
  TurnScene s;
  const Eigen::Vector3d tilt(0, 1.5e-3 / kYawRate, 0);
  build_scene(s, constant_turn(), 8, 4, tilt, true);
  const Eigen::Vector3d bent_bias = s.true_bias.gyro + Eigen::Vector3d(1.5e-3, 0, 0);
  for (KeyFrame* kf : s.kfs) kf->nav.bias.gyro = bent_bias;
  SlamConfig config;
  config.sequential = true;
  config.inertial = true;
  config.refinement_visual_ba_iterations = visual_ba_iterations;
  LocalMapper mapper(s.map, false);
  Tracker tracker(s.map, config);
  detail::InertialMapping mapping(s.map, tracker, mapper, config);
  // Initialized 15 s before the last keyframe, refined once: the next keyframe refines again.
  mapping.restore(s.kfs.back()->timestamp_ns - 15'000'000'000, 1);
  mapping.on_keyframe(s.kfs.back());
  EXPECT_EQ(mapping.refinements(), 2);
  const std::vector<InertialEvent> events = mapping.events();
  EXPECT_TRUE(!events.empty() && events.back().kind == "refined") << (events.empty() ? "" : events.back().detail);
  return (s.kfs.back()->nav.bias.gyro - s.true_bias.gyro).norm() / s.true_bias.gyro.norm();
}

TEST(InertialRefinement, AVisualBaFirstUndoesTheBendOfTheGyroBiasError) {
  // Issue 21's target: the gyro bias within 10 % of the true one (1.1 mrad/s here; the bend is
  // 1.5 mrad/s).
  EXPECT_GT(refined_gyro_bias_relative_error(0), 0.1) << "refined on the bent poses";
  EXPECT_LT(refined_gyro_bias_relative_error(SlamConfig{}.refinement_visual_ba_iterations), 0.1);
}

}  // namespace
}  // namespace orbgpu::slam
