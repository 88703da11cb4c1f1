#include "inertial_cost.hpp"

#include <cmath>
#include <stdexcept>

#include <Eigen/Eigenvalues>

#include "orbgpu/slam/so3.hpp"

namespace orbgpu::slam::detail {

namespace {

using Jacobian93 = Eigen::Matrix<double, 9, 3>;

// The unwhitened inertial residual and its Jacobians with respect to the body variables:
// right rotation perturbations phi of R_wb, world positions, velocities, biases and gravity.
struct InertialTerms {
  Eigen::Matrix<double, 9, 1> r;
  Jacobian93 phi_i, p_i, v_i, bg, ba, phi_j, p_j, v_j, g;
};

struct BodyState {
  const Eigen::Matrix3d& R;
  const Eigen::Vector3d& p;
  Eigen::Vector3d v;
};

InertialTerms inertial_terms(const PreintegratedDeltas& d, const BodyState& i, const BodyState& j, const Eigen::Vector3d& bg,
                             const Eigen::Vector3d& ba, const Eigen::Vector3d& g, bool jacobians) {
  InertialTerms t;
  const Eigen::Vector3d dbg = bg - d.linearization_bias.gyro, dba = ba - d.linearization_bias.accel;
  const Eigen::Vector3d rot_update = d.JRg * dbg;
  const Eigen::Matrix3d dR = d.dR * so3_exp(rot_update);
  const Eigen::Matrix3d Ri_t = i.R.transpose();
  const Eigen::Matrix3d E = dR.transpose() * Ri_t * j.R;
  const Eigen::Vector3d e_r = so3_log(E);
  const Eigen::Vector3d dv = Ri_t * (j.v - i.v - g * d.dt);
  const Eigen::Vector3d dp = Ri_t * (j.p - i.p - i.v * d.dt - 0.5 * g * d.dt * d.dt);
  t.r << e_r, dv - (d.dV + d.JVg * dbg + d.JVa * dba), dp - (d.dP + d.JPg * dbg + d.JPa * dba);
  if (!jacobians) return t;

  const Eigen::Matrix3d inv_Jr = inverse_right_jacobian(e_r);
  for (Jacobian93* J : {&t.phi_i, &t.p_i, &t.v_i, &t.bg, &t.ba, &t.phi_j, &t.p_j, &t.v_j, &t.g}) J->setZero();
  t.phi_i.block<3, 3>(0, 0) = -inv_Jr * j.R.transpose() * i.R;
  t.phi_i.block<3, 3>(3, 0) = skew(dv);
  t.phi_i.block<3, 3>(6, 0) = skew(dp);
  t.p_i.block<3, 3>(6, 0) = -Ri_t;
  t.v_i.block<3, 3>(3, 0) = -Ri_t;
  t.v_i.block<3, 3>(6, 0) = -Ri_t * d.dt;
  t.bg.block<3, 3>(0, 0) = -inv_Jr * E.transpose() * right_jacobian(rot_update) * d.JRg;
  t.bg.block<3, 3>(3, 0) = -d.JVg;
  t.bg.block<3, 3>(6, 0) = -d.JPg;
  t.ba.block<3, 3>(3, 0) = -d.JVa;
  t.ba.block<3, 3>(6, 0) = -d.JPa;
  t.phi_j.block<3, 3>(0, 0) = inv_Jr;
  t.p_j.block<3, 3>(6, 0) = Ri_t;
  t.v_j.block<3, 3>(3, 0) = Ri_t;
  t.g.block<3, 3>(3, 0) = -Ri_t * d.dt;
  t.g.block<3, 3>(6, 0) = -0.5 * Ri_t * d.dt * d.dt;
  return t;
}

// Writes m to Ceres' row-major array.
template <int R, int N>
void store(double* out, const Eigen::Matrix<double, R, N>& m) {
  Eigen::Map<Eigen::Matrix<double, R, N, N == 1 ? Eigen::ColMajor : Eigen::RowMajor>> map(out);
  map = m;
}

Eigen::Vector3d vec3(const double* p) { return Eigen::Map<const Eigen::Vector3d>(p); }

}  // namespace

Matrix9d square_root_information(const Matrix9d& info) {
  const Eigen::SelfAdjointEigenSolver<Matrix9d> eig(0.5 * (info + info.transpose()));
  const Eigen::Matrix<double, 9, 1> root = eig.eigenvalues().cwiseMax(0.0).cwiseSqrt();
  return root.asDiagonal() * eig.eigenvectors().transpose();
}

PreintegratedDeltas PreintegratedDeltas::of(const ImuPreintegration& p) {
  if (p.empty()) throw std::invalid_argument("inertial residual: the preintegration holds no measurement");
  PreintegratedDeltas d;
  d.dt = p.dt();
  d.dR = p.delta_rotation();
  d.dV = p.delta_velocity();
  d.dP = p.delta_position();
  d.JRg = p.JRg();
  d.JVg = p.JVg();
  d.JVa = p.JVa();
  d.JPg = p.JPg();
  d.JPa = p.JPa();
  d.linearization_bias = p.linearization_bias();
  d.sqrt_information = square_root_information(p.information());
  return d;
}

PreintegratedDeltas PreintegratedDeltas::of(const ImuPreintegration& p, const Matrix9d& added_covariance) {
  if (!added_covariance.allFinite()) throw std::invalid_argument("inertial residual: the added covariance is not finite");
  PreintegratedDeltas d = of(p);
  if (added_covariance.isZero(0.0)) return d;
  const Matrix9d C = p.covariance().topLeftCorner<9, 9>() + added_covariance;
  const Eigen::SelfAdjointEigenSolver<Matrix9d> eig(0.5 * (C + C.transpose()));
  const double floor = eig.eigenvalues().maxCoeff() * 1e-12;
  Eigen::Matrix<double, 9, 1> inverse_root = Eigen::Matrix<double, 9, 1>::Zero();
  for (int k = 0; k < 9; ++k)
    if (eig.eigenvalues()(k) > floor) inverse_root(k) = 1.0 / std::sqrt(eig.eigenvalues()(k));
  d.sqrt_information = inverse_root.asDiagonal() * eig.eigenvectors().transpose();
  return d;
}

BodyPose body_pose(const Rigid3& T0_cw, const double* update, const Rigid3& T_cb) {
  const Eigen::Vector3d w = vec3(update), t = vec3(update + 3);
  const Eigen::Matrix3d E = so3_exp(w);
  const Eigen::Matrix3d R_wc = (E * T0_cw.R).transpose();
  const Eigen::Vector3d t_cw = E * T0_cw.t + t;
  BodyPose b;
  b.R_wb = R_wc * T_cb.R;
  b.p_wb = R_wc * (T_cb.t - t_cw);
  // exp(w + dw) ~= exp(Jl(w) dw) exp(w), Jl(w) = Jr(-w).
  const Eigen::Matrix3d Jl = right_jacobian(-w);
  b.dphi_dupdate.leftCols<3>() = -T_cb.R.transpose() * Jl;
  b.dphi_dupdate.rightCols<3>().setZero();
  b.dp_dupdate.leftCols<3>() = R_wc * skew(T_cb.t - t) * Jl;
  b.dp_dupdate.rightCols<3>() = -R_wc;
  return b;
}

InertialCost::InertialCost(const ImuPreintegration& preintegration, const Rigid3& T0_cw_i, const Rigid3& T0_cw_j, const Rigid3& T_bc)
    : d_(PreintegratedDeltas::of(preintegration)), T0_i_(T0_cw_i), T0_j_(T0_cw_j), T_cb_(T_bc.inverse()) {}

bool InertialCost::Evaluate(double const* const* parameters, double* residuals, double** jacobians) const {
  const BodyPose bi = body_pose(T0_i_, parameters[0], T_cb_);
  const BodyPose bj = body_pose(T0_j_, parameters[4], T_cb_);
  const InertialTerms t = inertial_terms(d_, {bi.R_wb, bi.p_wb, vec3(parameters[1])}, {bj.R_wb, bj.p_wb, vec3(parameters[5])},
                                         vec3(parameters[2]), vec3(parameters[3]), gravity_vector(), jacobians != nullptr);
  const Matrix9d& S = d_.sqrt_information;
  store<9, 1>(residuals, S * t.r);
  if (!jacobians) return true;
  if (jacobians[0]) store<9, 6>(jacobians[0], S * (t.phi_i * bi.dphi_dupdate + t.p_i * bi.dp_dupdate));
  if (jacobians[1]) store<9, 3>(jacobians[1], S * t.v_i);
  if (jacobians[2]) store<9, 3>(jacobians[2], S * t.bg);
  if (jacobians[3]) store<9, 3>(jacobians[3], S * t.ba);
  if (jacobians[4]) store<9, 6>(jacobians[4], S * (t.phi_j * bj.dphi_dupdate + t.p_j * bj.dp_dupdate));
  if (jacobians[5]) store<9, 3>(jacobians[5], S * t.v_j);
  return true;
}

Eigen::Matrix3d gravity_rotation(const Eigen::Matrix3d& R_wg0, const double* ab) {
  return R_wg0 * so3_exp(Eigen::Vector3d(ab[0], ab[1], 0.0));
}

InertialGravityCost::InertialGravityCost(const ImuPreintegration& preintegration, const Rigid3& T_wb_i, const Rigid3& T_wb_j,
                                         const Eigen::Matrix3d& R_wg0, const Matrix9d& pose_covariance)
    : d_(PreintegratedDeltas::of(preintegration, pose_covariance)), T_wb_i_(T_wb_i), T_wb_j_(T_wb_j), R_wg0_(R_wg0) {}

bool InertialGravityCost::Evaluate(double const* const* parameters, double* residuals, double** jacobians) const {
  const Eigen::Vector3d theta(parameters[4][0], parameters[4][1], 0.0);
  const Eigen::Matrix3d R_wg = gravity_rotation(R_wg0_, parameters[4]);
  const Eigen::Vector3d g_inertial = gravity_vector();
  const InertialTerms t = inertial_terms(d_, {T_wb_i_.R, T_wb_i_.t, vec3(parameters[0])}, {T_wb_j_.R, T_wb_j_.t, vec3(parameters[1])},
                                         vec3(parameters[2]), vec3(parameters[3]), R_wg * g_inertial, jacobians != nullptr);
  const Matrix9d& S = d_.sqrt_information;
  store<9, 1>(residuals, S * t.r);
  if (!jacobians) return true;
  if (jacobians[0]) store<9, 3>(jacobians[0], S * t.v_i);
  if (jacobians[1]) store<9, 3>(jacobians[1], S * t.v_j);
  if (jacobians[2]) store<9, 3>(jacobians[2], S * t.bg);
  if (jacobians[3]) store<9, 3>(jacobians[3], S * t.ba);
  if (jacobians[4]) {
    // Exp(theta + d) ~= Exp(theta) Exp(Jr(theta) d): g moves by -R_wg [g_I]x Jr(theta) d.
    const Eigen::Matrix<double, 3, 2> dg = (-R_wg * skew(g_inertial) * right_jacobian(theta)).leftCols<2>();
    store<9, 2>(jacobians[4], S * t.g * dg);
  }
  return true;
}

BiasWalkCost::BiasWalkCost(const ImuPreintegration& preintegration) {
  if (preintegration.empty()) throw std::invalid_argument("bias random walk: the preintegration holds no measurement");
  // The walk accumulated over the interval is isotropic: walk^2 * dt on each axis.
  sqrt_info_gyro_ = 1.0 / std::sqrt(preintegration.covariance()(9, 9));
  sqrt_info_accel_ = 1.0 / std::sqrt(preintegration.covariance()(12, 12));
}

bool BiasWalkCost::Evaluate(double const* const* parameters, double* residuals, double** jacobians) const {
  Eigen::Map<Eigen::Matrix<double, 6, 1>> r(residuals);
  r.head<3>() = sqrt_info_gyro_ * (vec3(parameters[2]) - vec3(parameters[0]));
  r.tail<3>() = sqrt_info_accel_ * (vec3(parameters[3]) - vec3(parameters[1]));
  if (!jacobians) return true;
  const double scale[4] = {-sqrt_info_gyro_, -sqrt_info_accel_, sqrt_info_gyro_, sqrt_info_accel_};
  for (int k = 0; k < 4; ++k) {
    if (!jacobians[k]) continue;
    Eigen::Map<Eigen::Matrix<double, 6, 3, Eigen::RowMajor>> J(jacobians[k]);
    J.setZero();
    J.block<3, 3>(k % 2 == 0 ? 0 : 3, 0) = scale[k] * Eigen::Matrix3d::Identity();
  }
  return true;
}

BiasPriorCost::BiasPriorCost(const Eigen::Vector3d& prior, double information) : prior_(prior) {
  if (!(information > 0) || !std::isfinite(information) || !prior.allFinite())
    throw std::invalid_argument("bias prior: the information must be positive and finite and the prior finite");
  sqrt_info_ = std::sqrt(information);
}

bool BiasPriorCost::Evaluate(double const* const* parameters, double* residuals, double** jacobians) const {
  store<3, 1>(residuals, sqrt_info_ * (vec3(parameters[0]) - prior_));
  if (jacobians && jacobians[0]) store<3, 3>(jacobians[0], sqrt_info_ * Eigen::Matrix3d::Identity());
  return true;
}

NavStatePriorCost::NavStatePriorCost(const NavState& prior, const Matrix15d& information, const Rigid3& T0_cw, const Rigid3& T_bc)
    : prior_(prior), T0_(T0_cw), T_cb_(T_bc.inverse()) {
  if (!prior.R_wb.allFinite() || !prior.p_wb.allFinite() || !prior.v_wb.allFinite() || !prior.bias.gyro.allFinite() ||
      !prior.bias.accel.allFinite() || !information.allFinite())
    throw std::invalid_argument("navigation-state prior: the prior or its information is not finite");
  const Eigen::SelfAdjointEigenSolver<Matrix15d> eig(0.5 * (information + information.transpose()));
  const Eigen::Matrix<double, 15, 1> root = eig.eigenvalues().cwiseMax(0.0).cwiseSqrt();
  sqrt_info_ = root.asDiagonal() * eig.eigenvectors().transpose();
}

bool NavStatePriorCost::Evaluate(double const* const* parameters, double* residuals, double** jacobians) const {
  const BodyPose b = body_pose(T0_, parameters[0], T_cb_);
  const Eigen::Matrix3d Rp_t = prior_.R_wb.transpose();
  const Eigen::Vector3d e_r = so3_log(Rp_t * b.R_wb);
  Eigen::Matrix<double, 15, 1> r;
  r << e_r, Rp_t * (b.p_wb - prior_.p_wb), vec3(parameters[1]) - prior_.v_wb, vec3(parameters[2]) - prior_.bias.gyro,
      vec3(parameters[3]) - prior_.bias.accel;
  store<15, 1>(residuals, sqrt_info_ * r);
  if (!jacobians) return true;
  if (jacobians[0]) {
    Eigen::Matrix<double, 15, 6> J = Eigen::Matrix<double, 15, 6>::Zero();
    J.topRows<3>() = inverse_right_jacobian(e_r) * b.dphi_dupdate;
    J.middleRows<3>(3) = Rp_t * b.dp_dupdate;
    store<15, 6>(jacobians[0], sqrt_info_ * J);
  }
  for (int k = 1; k < 4; ++k) {
    if (!jacobians[k]) continue;
    Eigen::Matrix<double, 15, 3> J = Eigen::Matrix<double, 15, 3>::Zero();
    J.middleRows<3>(3 + 3 * k) = Eigen::Matrix3d::Identity();
    store<15, 3>(jacobians[k], sqrt_info_ * J);
  }
  return true;
}

}  // namespace orbgpu::slam::detail
