#include "inertial_ba_terms.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "inertial_cost.hpp"
#include "orbgpu/slam/so3.hpp"

namespace orbgpu::slam::detail {

InertialBaTerms::InertialBaTerms(const std::vector<BaKeyFrame>& keyframes, int optimized, const Rigid3& T_bc, bool hold_root_gyro_bias)
    : T_bc_(T_bc) {
  std::map<const KeyFrame*, int> state_of;  // lookup only, never iterated
  for (std::size_t k = 0; k < keyframes.size(); ++k) {
    KeyFrame* kf = keyframes[k].kf;
    if (!kf->has_nav || kf->bad) continue;
    state_of[kf] = static_cast<int>(states_.size());
    // A map's root keeps its pose (the gauge) but not its velocity (and, in local BA, not its
    // accel bias). Its gyro bias, the initialization's (or its last refinement's) estimate,
    // starts the bias random walk while the window reaches back to the root: free, it lets a
    // window turning steadily (a constant body rate) trade a horizontal gyro-bias error d for an
    // accel-bias error g d / yaw rate (the IMU reads alike), and the poses bend to it. Where the
    // rate varies, the attitude error no longer circles at d / rate and the IMU tells them apart.
    const bool fixed = static_cast<int>(k) >= optimized;
    states_.push_back({static_cast<int>(k), kf, kf->nav, fixed, fixed});
  }
  for (std::size_t j = 0; j < states_.size(); ++j) {
    const KeyFrame* kf = states_[j].kf;
    if (!kf->previous || !kf->imu_from_previous || kf->imu_from_previous->empty()) continue;
    const auto it = state_of.find(kf->previous);
    if (it == state_of.end()) continue;
    if (states_[static_cast<std::size_t>(it->second)].fixed && states_[j].fixed) continue;
    links_.push_back({it->second, static_cast<int>(j), *kf->imu_from_previous});
  }
  std::vector<const ImuPreintegration*> intervals;
  for (const Link& l : links_) intervals.push_back(&l.preintegration);
  if (hold_root_gyro_bias && turns_steadily(intervals))
    for (State& s : states_) s.gyro_bias_fixed = s.gyro_bias_fixed || s.kf->is_root;
}

bool InertialBaTerms::turns_steadily(const std::vector<const ImuPreintegration*>& intervals) {
  // The intervals' mean body rates (rotation vector / dt), weighted by their length: their RMS
  // deviation from the window's mean rate against that mean's size.
  double span = 0;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const ImuPreintegration* p : intervals) {
    mean += so3_log(p->delta_rotation());
    span += p->dt();
  }
  if (!(span > 0)) return false;
  mean /= span;
  double spread = 0;
  for (const ImuPreintegration* p : intervals) {
    const double dt = p->dt();
    spread += dt * (so3_log(p->delta_rotation()) / dt - mean).squaredNorm();
  }
  spread = std::sqrt(spread / span);
  return mean.norm() > 0 && spread < kSteadyTurnRatio * mean.norm();
}

void InertialBaTerms::add(BundleProblem& problem, const std::vector<BaKeyFrame>&, const std::vector<int>& pose_of) {
  for (State& s : states_) {
    s.v = problem.add_block(s.nav.v_wb.data(), 3, s.fixed);
    s.bg = problem.add_block(s.nav.bias.gyro.data(), 3, s.gyro_bias_fixed);
    s.ba = problem.add_block(s.nav.bias.accel.data(), 3, s.fixed);
  }
  for (const Link& l : links_) {
    const State& a = states_[static_cast<std::size_t>(l.i)];
    const State& b = states_[static_cast<std::size_t>(l.j)];
    const int pa = pose_of[static_cast<std::size_t>(a.slot)], pb = pose_of[static_cast<std::size_t>(b.slot)];
    auto* cost = new InertialCost(l.preintegration, problem.pose_origin(pa), problem.pose_origin(pb), T_bc_);
    problem.add_residual(cost, nullptr,
                         {problem.pose_update(pa), problem.block(a.v), problem.block(a.bg), problem.block(a.ba),
                          problem.pose_update(pb), problem.block(b.v)});
    problem.add_residual(new BiasWalkCost(l.preintegration), nullptr,
                         {problem.block(a.bg), problem.block(a.ba), problem.block(b.bg), problem.block(b.ba)});
  }
}

void InertialBaTerms::read(BundleProblem& problem) {
  const auto vec = [&](int b) { return Eigen::Vector3d(problem.block(b)[0], problem.block(b)[1], problem.block(b)[2]); };
  for (State& s : states_) {
    if (s.fixed) continue;
    s.nav.v_wb = vec(s.v);
    if (!s.gyro_bias_fixed) s.nav.bias.gyro = vec(s.bg);
    s.nav.bias.accel = vec(s.ba);
  }
}

void InertialBaTerms::apply() {
  for (const State& s : states_) {
    if (s.fixed || s.kf->bad) continue;
    s.kf->nav.v_wb = s.nav.v_wb;
    s.kf->nav.bias = s.nav.bias;
    set_body_pose(s.kf->nav, s.kf->T_cw, T_bc_);
  }
  // Each interval is linearized at the bias of the keyframe it starts from.
  for (const State& s : states_) {
    KeyFrame* kf = s.kf;
    if (kf->bad || !kf->previous || !kf->imu_from_previous || kf->imu_from_previous->empty()) continue;
    if (kf->imu_from_previous->needs_reintegration(kf->previous->nav.bias))
      kf->imu_from_previous->reintegrate(kf->previous->nav.bias);
  }
}

}  // namespace orbgpu::slam::detail
