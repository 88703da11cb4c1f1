#include "inertial_initializer.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include <ceres/ceres.h>

#include "inertial_cost.hpp"
#include "orbgpu/slam/so3.hpp"

namespace orbgpu::slam::detail {

namespace {

void validate(const InertialInitInput& in) {
  if (in.T_cw.size() < 2) throw std::invalid_argument("inertial initialization: needs at least two keyframes, got " + std::to_string(in.T_cw.size()));
  if (in.preintegrations.size() + 1 != in.T_cw.size())
    throw std::invalid_argument("inertial initialization: " + std::to_string(in.T_cw.size()) + " keyframes need " + std::to_string(in.T_cw.size() - 1) +
                                " preintegrations, got " + std::to_string(in.preintegrations.size()));
  for (std::size_t k = 0; k < in.preintegrations.size(); ++k)
    if (!in.preintegrations[k] || in.preintegrations[k]->empty())
      throw std::invalid_argument("inertial initialization: preintegration " + std::to_string(k) + " is missing or empty");
  for (std::size_t k = 0; k < in.T_cw.size(); ++k)
    if (!in.T_cw[k].R.allFinite() || !in.T_cw[k].t.allFinite())
      throw std::invalid_argument("inertial initialization: the pose of keyframe " + std::to_string(k) + " is not finite");
  if (!in.T_bc.R.allFinite() || !in.T_bc.t.allFinite()) throw std::invalid_argument("inertial initialization: T_bc is not finite");
}

std::vector<Rigid3> body_poses(const InertialInitInput& in) {
  const Rigid3 T_cb = in.T_bc.inverse();
  std::vector<Rigid3> out;
  for (const Rigid3& T_cw : in.T_cw) out.push_back(T_cw.inverse() * T_cb);
  return out;
}

// The rotation taking (0, 0, -1) onto `down` about their common normal (ORB-SLAM3's guess).
Eigen::Matrix3d rotation_to_gravity(const Eigen::Vector3d& down) {
  const Eigen::Vector3d gI(0, 0, -1);
  const Eigen::Vector3d axis = gI.cross(down);
  const double s = axis.norm(), c = gI.dot(down);
  if (s < 1e-12) return c > 0 ? Eigen::Matrix3d::Identity() : so3_exp(Eigen::Vector3d(M_PI, 0, 0));
  return so3_exp(axis / s * std::atan2(s, c));
}

}  // namespace

Matrix9d fixed_pose_covariance(double dt, const InertialInitOptions& options) {
  const double sr = options.keyframe_rotation_sigma_rad, sp = options.keyframe_position_sigma_m;
  if (!(sr >= 0) || !(sp >= 0) || !std::isfinite(sr) || !std::isfinite(sp))
    throw std::invalid_argument("inertial initialization: the keyframe pose sigmas must be finite and not negative");
  Matrix9d C = Matrix9d::Zero();
  // Rotation: both attitudes. Velocity: keyframe i's attitude error turns the velocity change,
  // about g dt. Position: both positions, and the attitude turning 0.5 g dt^2.
  C.block<3, 3>(0, 0).diagonal().setConstant(2 * sr * sr);
  C.block<3, 3>(3, 3).diagonal().setConstant(std::pow(sr * kGravityMagnitude * dt, 2));
  C.block<3, 3>(6, 6).diagonal().setConstant(2 * sp * sp + std::pow(sr * 0.5 * kGravityMagnitude * dt * dt, 2));
  return C;
}

InertialExcitation measure_excitation(const InertialInitInput& input, const InertialInitOptions& options) {
  validate(input);
  const std::vector<Rigid3> T_wb = body_poses(input);
  InertialExcitation e;
  e.keyframes = static_cast<int>(T_wb.size());
  std::vector<Eigen::Vector3d> force;
  for (std::size_t k = 0; k < input.preintegrations.size(); ++k) {
    const ImuPreintegration& p = *input.preintegrations[k];
    e.span_s += p.dt();
    force.push_back(T_wb[k].R * p.delta_velocity(input.prior_bias) / p.dt());
  }
  for (const Rigid3& T : T_wb) e.rotation_rad = std::max(e.rotation_rad, so3_log(T_wb.front().R.transpose() * T.R).norm());
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& f : force) mean += f / static_cast<double>(force.size());
  double spread = 0;
  for (const Eigen::Vector3d& f : force) spread += (f - mean).squaredNorm() / static_cast<double>(force.size());
  e.acceleration = std::sqrt(spread);

  std::ostringstream why;
  if (e.keyframes < options.min_keyframes) why << e.keyframes << " keyframes < " << options.min_keyframes << "; ";
  if (e.span_s < options.min_span_s) why << "time span " << e.span_s << " s < " << options.min_span_s << " s; ";
  if (e.rotation_rad < options.min_rotation_rad)
    why << "rotation " << e.rotation_rad << " rad < " << options.min_rotation_rad << " rad (the accelerometer bias cannot be told from the gravity direction); ";
  if (e.acceleration < options.min_acceleration) why << "acceleration " << e.acceleration << " m/s^2 < " << options.min_acceleration << " m/s^2; ";
  e.reason = why.str();
  if (!e.reason.empty()) e.reason.resize(e.reason.size() - 2);
  e.sufficient = e.reason.empty();
  return e;
}

InertialInitResult initialize_inertial(const InertialInitInput& input, const InertialInitOptions& options) {
  InertialInitResult result;
  result.excitation = measure_excitation(input, options);
  if (!result.excitation.sufficient) {
    result.message = "not enough excitation: " + result.excitation.reason;
    return result;
  }
  const std::vector<Rigid3> T_wb = body_poses(input);
  const std::size_t n = T_wb.size();

  // Initial guess: gravity along the sum of -R_wb dV, velocities by finite differences.
  Eigen::Vector3d down = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k + 1 < n; ++k) down -= T_wb[k].R * input.preintegrations[k]->delta_velocity(input.prior_bias);
  const Eigen::Matrix3d R_wg0 = rotation_to_gravity(down.normalized());
  std::vector<Eigen::Vector3d> v(n);
  for (std::size_t k = 0; k + 1 < n; ++k) v[k] = (T_wb[k + 1].t - T_wb[k].t) / input.preintegrations[k]->dt();
  v[n - 1] = v[n - 2];
  double bg[3] = {input.prior_bias.gyro.x(), input.prior_bias.gyro.y(), input.prior_bias.gyro.z()};
  double ba[3] = {input.prior_bias.accel.x(), input.prior_bias.accel.y(), input.prior_bias.accel.z()};
  double ab[2] = {0, 0};

  // The preintegrations as given, or copies re-linearized at the estimate.
  std::vector<ImuPreintegration> relinearized;
  std::vector<const ImuPreintegration*> preint = input.preintegrations;
  for (int round = 0;; ++round) {
    ceres::Problem::Options problem_options;
    problem_options.cost_function_ownership = ceres::TAKE_OWNERSHIP;
    ceres::Problem problem(problem_options);
    std::vector<ceres::ResidualBlockId> inertial_blocks;
    for (std::size_t k = 0; k + 1 < n; ++k) {
      auto* cost = new InertialGravityCost(*preint[k], T_wb[k], T_wb[k + 1], R_wg0, fixed_pose_covariance(preint[k]->dt(), options));
      inertial_blocks.push_back(problem.AddResidualBlock(cost, nullptr, v[k].data(), v[k + 1].data(), bg, ba, ab));
    }
    problem.AddResidualBlock(new BiasPriorCost(input.prior_bias.gyro, options.gyro_prior_information), nullptr, bg);
    problem.AddResidualBlock(new BiasPriorCost(input.prior_bias.accel, options.accel_prior_information), nullptr, ba);

    ceres::Solver::Options solver;
    solver.linear_solver_type = ceres::DENSE_QR;
    solver.num_threads = 1;
    solver.max_num_iterations = options.max_iterations;
    solver.function_tolerance = 1e-12;
    solver.gradient_tolerance = 1e-14;
    solver.parameter_tolerance = 1e-12;
    solver.logging_type = ceres::SILENT;
    ceres::Solver::Summary summary;
    ceres::Solve(solver, &problem, &summary);
    if (round == 0) result.initial_cost = summary.initial_cost;
    result.final_cost = summary.final_cost;
    result.iterations += static_cast<int>(summary.iterations.size());
    if (!summary.IsSolutionUsable()) {
      result.message = "the solver failed: " + summary.message;
      return result;
    }
    ceres::Problem::EvaluateOptions evaluate;
    evaluate.residual_blocks = inertial_blocks;
    evaluate.num_threads = 1;
    double inertial_cost = 0;
    problem.Evaluate(evaluate, &inertial_cost, nullptr, nullptr, nullptr);
    result.normalized_cost = 2 * inertial_cost / (9.0 * static_cast<double>(n - 1));
    const ImuBias estimate{Eigen::Vector3d(bg[0], bg[1], bg[2]), Eigen::Vector3d(ba[0], ba[1], ba[2])};
    const bool moved = std::any_of(preint.begin(), preint.end(), [&](const ImuPreintegration* p) { return p->needs_reintegration(estimate); });
    if (!moved || round >= options.max_relinearizations) {
      result.message = "converged: " + summary.message;
      break;
    }
    relinearized.clear();
    relinearized.reserve(preint.size());
    for (const ImuPreintegration* p : input.preintegrations) {
      relinearized.push_back(*p);
      relinearized.back().reintegrate(estimate);
    }
    for (std::size_t k = 0; k < preint.size(); ++k) preint[k] = &relinearized[k];
  }
  result.R_wg = gravity_rotation(R_wg0, ab);
  result.velocities = v;
  result.bias = {Eigen::Vector3d(bg[0], bg[1], bg[2]), Eigen::Vector3d(ba[0], ba[1], ba[2])};
  result.success = result.R_wg.allFinite() && result.bias.gyro.allFinite() && result.bias.accel.allFinite();
  if (!result.success) result.message = "the estimate is not finite";
  return result;
}

Rigid3 gravity_aligned_from_visual(const Eigen::Matrix3d& R_wg) { return {R_wg.transpose(), Eigen::Vector3d::Zero()}; }

}  // namespace orbgpu::slam::detail
