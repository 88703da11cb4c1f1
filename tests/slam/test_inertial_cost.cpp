#include <cmath>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <vector>

#include <ceres/ceres.h>
#include <gtest/gtest.h>

#include "imu_test_support.hpp"
#include "inertial_cost.hpp"
#include "orbgpu/slam/imu_preintegration.hpp"
#include "orbgpu/slam/so3.hpp"

namespace orbgpu::slam {
namespace {

using detail::BiasPriorCost;
using detail::BiasWalkCost;
using detail::InertialCost;
using detail::InertialGravityCost;
using Params = std::vector<std::vector<double>>;

constexpr std::int64_t kSecond = 1'000'000'000;

Eigen::VectorXd evaluate(const ceres::CostFunction& cost, const Params& params) {
  std::vector<const double*> ptrs;
  for (const auto& p : params) ptrs.push_back(p.data());
  Eigen::VectorXd r(cost.num_residuals());
  EXPECT_TRUE(cost.Evaluate(ptrs.data(), r.data(), nullptr));
  return r;
}

// Analytic Jacobians of every block against central differences of the residual.
void expect_analytic_jacobians(const ceres::CostFunction& cost, const Params& params, double tolerance) {
  const int m = cost.num_residuals();
  const std::vector<int32_t>& sizes = cost.parameter_block_sizes();
  ASSERT_EQ(sizes.size(), params.size());
  std::vector<std::vector<double>> jac(sizes.size());
  std::vector<double*> jac_ptrs;
  std::vector<const double*> ptrs;
  for (std::size_t k = 0; k < sizes.size(); ++k) {
    ASSERT_EQ(static_cast<std::size_t>(sizes[k]), params[k].size());
    jac[k].assign(static_cast<std::size_t>(m * sizes[k]), 0.0);
    jac_ptrs.push_back(jac[k].data());
    ptrs.push_back(params[k].data());
  }
  Eigen::VectorXd r(m);
  ASSERT_TRUE(cost.Evaluate(ptrs.data(), r.data(), jac_ptrs.data()));
  EXPECT_LT((r - evaluate(cost, params)).norm(), 1e-12 * (1 + r.norm())) << "the residual must not depend on asking for Jacobians";
  for (std::size_t k = 0; k < sizes.size(); ++k) {
    const Eigen::MatrixXd analytic = Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(jac[k].data(), m, sizes[k]);
    Eigen::MatrixXd numeric(m, sizes[k]);
    for (int c = 0; c < sizes[k]; ++c) {
      const double h = 1e-6;
      Params plus = params, minus = params;
      plus[k][static_cast<std::size_t>(c)] += h;
      minus[k][static_cast<std::size_t>(c)] -= h;
      numeric.col(c) = (evaluate(cost, plus) - evaluate(cost, minus)) / (2 * h);
    }
    EXPECT_LT((numeric - analytic).norm(), tolerance * (numeric.norm() + 1e-9)) << "block " << k << "\nanalytic\n" << analytic << "\nnumeric\n" << numeric;
    EXPECT_GT(numeric.norm(), 0.0) << "block " << k << " has no effect: the check would be empty";
  }
}

Rigid3 body_from_camera() {
  Rigid3 T_bc;
  T_bc.R = so3_exp(Eigen::Vector3d(0.02, -1.55, 0.03));
  T_bc.t = {0.05, -0.02, 0.01};
  return T_bc;
}

Rigid3 truth_body_pose(const testing::BodyTruth& s) { return {s.R_wb, s.p}; }

// The 6-vector update of T0 that gives T_cw exactly.
std::vector<double> update_to(const Rigid3& T0, const Rigid3& T_cw) {
  const Eigen::Vector3d w = so3_log(T_cw.R * T0.R.transpose());
  const Eigen::Vector3d d = T_cw.t - so3_exp(w) * T0.t;
  return {w.x(), w.y(), w.z(), d.x(), d.y(), d.z()};
}

Rigid3 perturbed(const Rigid3& T, double angle, double shift) {
  return {so3_exp(Eigen::Vector3d(angle, -0.7 * angle, 0.4 * angle)) * T.R, T.t + Eigen::Vector3d(shift, 0.5 * shift, -shift)};
}

std::vector<double> v3(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

// Two keyframes 50 ms apart on the analytic trajectory, preintegrated from noiseless 1 MHz
// samples: the preintegration matches the truth to ~2e-7 relative (test_imu_preintegration).
struct Edge {
  static constexpr std::int64_t kTi = kSecond, kTj = kSecond + kSecond / 20;
  testing::AnalyticTrajectory traj = testing::wavy_trajectory();
  testing::BodyTruth i = traj.at(1.0), j = traj.at(1.05);
  Rigid3 T_bc = body_from_camera();
  ImuPreintegration preint = ImuPreintegration::from_samples(traj.samples(kTi - 2000, kTj + 2000, 1000), kTi, kTj, ImuBias{}, [] {
    ImuNoise n;
    n.rate_hz = 1e6;
    return n;
  }());
  Rigid3 T_cw_i = (truth_body_pose(i) * T_bc).inverse(), T_cw_j = (truth_body_pose(j) * T_bc).inverse();
  Rigid3 T0_i = perturbed(T_cw_i, 0.2, 0.3), T0_j = perturbed(T_cw_j, -0.25, 0.1);
};

const Edge& edge() {
  static const Edge e;
  return e;
}

TEST(InertialCost, ZeroAtGroundTruth) {
  const Edge& e = edge();
  const InertialCost cost(e.preint, e.T0_i, e.T0_j, e.T_bc);
  const Params truth = {update_to(e.T0_i, e.T_cw_i), v3(e.i.v), v3({0, 0, 0}), v3({0, 0, 0}), update_to(e.T0_j, e.T_cw_j), v3(e.j.v)};
  const Eigen::VectorXd r = evaluate(cost, truth);
  // Whitened: 1 is a one-sigma error of the IMU noise.
  EXPECT_LT(r.norm(), 1e-2) << r.transpose();
  // And clearly not zero away from it.
  Params off = truth;
  off[5][0] += 0.01;  // 1 cm/s
  EXPECT_GT(evaluate(cost, off).norm(), 10.0);
}

TEST(InertialCost, BodyPoseOfTheUpdateIsTheTrueBodyPose) {
  const Edge& e = edge();
  const std::vector<double> u = update_to(e.T0_i, e.T_cw_i);
  const detail::BodyPose b = detail::body_pose(e.T0_i, u.data(), e.T_bc.inverse());
  EXPECT_LT((b.R_wb - e.i.R_wb).norm(), 1e-12);
  EXPECT_LT((b.p_wb - e.i.p).norm(), 1e-12);
}

TEST(InertialCost, AnalyticJacobiansEqualNumerical) {
  const Edge& e = edge();
  const InertialCost cost(e.preint, e.T0_i, e.T0_j, e.T_bc);
  // Away from the truth, with biases and large updates, so no term vanishes.
  const Params at = {{0.1, -0.2, 0.15, 0.02, -0.03, 0.01}, v3(e.i.v + Eigen::Vector3d(0.01, -0.02, 0.005)), {0.02, -0.01, 0.03},
                     {0.1, -0.05, 0.08}, {-0.12, 0.05, 0.2, -0.01, 0.02, 0.03}, v3(e.j.v)};
  expect_analytic_jacobians(cost, at, 1e-5);
}

TEST(InertialCost, SolvesForAPerturbedEndPoseAndVelocity) {
  const Edge& e = edge();
  ceres::Problem problem;
  Params p = {update_to(e.T0_i, e.T_cw_i), v3(e.i.v), v3({0, 0, 0}), v3({0, 0, 0}), {0, 0, 0, 0, 0, 0}, v3(e.j.v + Eigen::Vector3d(0.05, 0, -0.05))};
  problem.AddResidualBlock(new InertialCost(e.preint, e.T0_i, e.T0_j, e.T_bc), nullptr, p[0].data(), p[1].data(), p[2].data(), p[3].data(),
                           p[4].data(), p[5].data());
  for (const int fixed : {0, 1, 2, 3}) problem.SetParameterBlockConstant(p[static_cast<std::size_t>(fixed)].data());
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_QR;
  options.num_threads = 1;
  options.max_num_iterations = 50;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  const Eigen::Map<const Eigen::Vector3d> w(p[4].data()), d(p[4].data() + 3);
  const Rigid3 T_cw = {so3_exp(w) * e.T0_j.R, so3_exp(w) * e.T0_j.t + d};
  EXPECT_LT(so3_log(T_cw.R * e.T_cw_j.R.transpose()).norm(), 1e-6);
  EXPECT_LT((T_cw.centre() - e.T_cw_j.centre()).norm(), 1e-6);
  EXPECT_LT((Eigen::Map<const Eigen::Vector3d>(p[5].data()) - e.j.v).norm(), 1e-5);
}

TEST(InertialCost, EmptyPreintegrationThrows) {
  const ImuPreintegration empty(ImuBias{}, ImuNoise{});
  EXPECT_THROW(InertialCost(empty, Rigid3{}, Rigid3{}, Rigid3{}), std::invalid_argument);
  EXPECT_THROW(BiasWalkCost{empty}, std::invalid_argument);
  EXPECT_THROW(InertialGravityCost(empty, Rigid3{}, Rigid3{}, Eigen::Matrix3d::Identity()), std::invalid_argument);
}

// The visual world differs from the gravity-aligned one by R_vw; gravity in it is R_vw g.
TEST(InertialGravityCost, ZeroAtGroundTruthAndAnalyticJacobians) {
  const Edge& e = edge();
  const Eigen::Matrix3d R_vw = so3_exp(Eigen::Vector3d(0.3, -0.2, 1.0));
  const Rigid3 T_vb_i = {R_vw * e.i.R_wb, R_vw * e.i.p}, T_vb_j = {R_vw * e.j.R_wb, R_vw * e.j.p};
  const double ab[2] = {0.05, -0.08};
  const Eigen::Matrix3d R_wg0 = R_vw * so3_exp(Eigen::Vector3d(ab[0], ab[1], 0)).transpose();
  ASSERT_LT((detail::gravity_rotation(R_wg0, ab) - R_vw).norm(), 1e-12);
  const InertialGravityCost cost(e.preint, T_vb_i, T_vb_j, R_wg0);
  const Params truth = {v3(R_vw * e.i.v), v3(R_vw * e.j.v), v3({0, 0, 0}), v3({0, 0, 0}), {ab[0], ab[1]}};
  EXPECT_LT(evaluate(cost, truth).norm(), 1e-2);
  Params tilted = truth;
  tilted[4][0] += 1e-2;  // 0.6 deg of tilt: 4.9 mm/s over 50 ms, about 10 sigma of the velocity
  EXPECT_GT(evaluate(cost, tilted).norm(), 5.0);
  const Params at = {v3(R_vw * e.i.v + Eigen::Vector3d(0.02, 0, -0.01)), v3(R_vw * e.j.v), {0.02, -0.01, 0.03}, {0.1, -0.05, 0.08}, {0.3, -0.4}};
  expect_analytic_jacobians(cost, at, 1e-5);
}

TEST(BiasWalkCost, WhitenedByTheAccumulatedWalk) {
  const Edge& e = edge();
  const BiasWalkCost cost(e.preint);
  const Params p = {{0.01, 0.02, 0.03}, {0.1, 0.2, 0.3}, {0.011, 0.02, 0.03}, {0.1, 0.2, 0.35}};
  const Eigen::VectorXd r = evaluate(cost, p);
  const ImuNoise& n = e.preint.noise();
  EXPECT_NEAR(r(0), 0.001 / (n.gyro_random_walk * std::sqrt(e.preint.dt())), 1e-6 * std::abs(r(0)));
  EXPECT_NEAR(r(5), 0.05 / (n.accel_random_walk * std::sqrt(e.preint.dt())), 1e-6 * std::abs(r(5)));
  EXPECT_NEAR(r(1), 0.0, 1e-9);
  expect_analytic_jacobians(cost, p, 1e-6);
}

TEST(BiasPriorCost, ValueJacobianAndBadInformation) {
  const BiasPriorCost cost(Eigen::Vector3d(0.1, 0, -0.1), 1e4);
  const Params p = {{0.2, 0, -0.1}};
  EXPECT_NEAR(evaluate(cost, p)(0), 10.0, 1e-9);
  expect_analytic_jacobians(cost, p, 1e-6);
  EXPECT_THROW(BiasPriorCost(Eigen::Vector3d::Zero(), 0.0), std::invalid_argument);
  EXPECT_THROW(BiasPriorCost(Eigen::Vector3d::Zero(), -1.0), std::invalid_argument);
  EXPECT_THROW(BiasPriorCost(Eigen::Vector3d::Zero(), INFINITY), std::invalid_argument);
}

TEST(NavStatePriorCost, ZeroAtThePriorAndAnalyticJacobians) {
  const Edge& e = edge();
  NavState prior;
  prior.R_wb = e.i.R_wb;
  prior.p_wb = e.i.p;
  prior.v_wb = e.i.v;
  prior.bias.gyro = {0.01, 0.0, -0.01};
  prior.bias.accel = {0.0, 0.05, 0.0};
  // A full, well-conditioned information (as a marginal Hessian would be).
  Eigen::Matrix<double, 15, 15> M = Eigen::Matrix<double, 15, 15>::Identity();
  for (int r = 0; r < 15; ++r)
    for (int c = 0; c < 15; ++c) M(r, c) += 0.1 * std::sin(1.0 + r * 15 + c);
  const Matrix15d info = M * M.transpose() * 1e4;
  const detail::NavStatePriorCost cost(prior, info, e.T0_i, e.T_bc);
  const Params at_prior = {update_to(e.T0_i, e.T_cw_i), v3(prior.v_wb), v3(prior.bias.gyro), v3(prior.bias.accel)};
  EXPECT_LT(evaluate(cost, at_prior).norm(), 1e-8);
  // Away from it: the whitened residual is the information's norm of the state error.
  Params off = at_prior;
  off[1][2] += 0.01;
  Eigen::Matrix<double, 15, 1> e15 = Eigen::Matrix<double, 15, 1>::Zero();
  e15(8) = 0.01;
  EXPECT_NEAR(evaluate(cost, off).squaredNorm(), e15.dot(info * e15), 1e-9 * e15.dot(info * e15));
  const Params at = {{0.1, -0.2, 0.15, 0.02, -0.03, 0.01}, {0.3, 0.1, -0.2}, {0.02, -0.01, 0.03}, {0.1, -0.05, 0.08}};
  expect_analytic_jacobians(cost, at, 1e-5);
  Matrix15d bad = info;
  bad(3, 4) = std::nan("");
  EXPECT_THROW(detail::NavStatePriorCost(prior, bad, e.T0_i, e.T_bc), std::invalid_argument);
}

TEST(SquareRootInformation, SquaresBackToTheInformation) {
  const Matrix9d info = edge().preint.information();
  const Matrix9d S = detail::square_root_information(info);
  EXPECT_LT((S.transpose() * S - info).norm(), 1e-9 * info.norm());
}

TEST(PreintegratedDeltas, AddedCovarianceWhitensByTheSum) {
  const ImuPreintegration& p = edge().preint;
  Matrix9d added = Matrix9d::Zero();
  added.diagonal() << 2e-6, 2e-6, 2e-6, 4e-5, 4e-5, 4e-5, 8e-6, 8e-6, 8e-6;
  const Matrix9d S = detail::PreintegratedDeltas::of(p, added).sqrt_information;
  const Matrix9d C = p.covariance().topLeftCorner<9, 9>() + added;
  EXPECT_LT((S.transpose() * S * C - Matrix9d::Identity()).norm(), 1e-9);
  // Nothing added: the preintegration's own whitening.
  EXPECT_EQ(detail::PreintegratedDeltas::of(p, Matrix9d::Zero()).sqrt_information, detail::PreintegratedDeltas::of(p).sqrt_information);
  added(0, 0) = std::nan("");
  EXPECT_THROW((void)detail::PreintegratedDeltas::of(p, added), std::invalid_argument);
}

}  // namespace
}  // namespace orbgpu::slam
