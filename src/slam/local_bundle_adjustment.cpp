#include "orbgpu/slam/local_bundle_adjustment.hpp"

#include <cmath>
#include <map>

#include <ceres/ceres.h>

#include "orbgpu/slam/keyframe.hpp"
#include "orbgpu/slam/map_point.hpp"
#include "orbgpu/slam/pose_optimizer.hpp"
#include "reprojection_cost.hpp"

namespace orbgpu::slam {

namespace {

detail::Observation observation(const KeyFrame& kf, int index) {
  const FrameContext& ctx = *kf.ctx;
  const cv::KeyPoint& k = kf.features->keys[static_cast<std::size_t>(index)];
  detail::Observation o;
  o.u = k.pt.x;
  o.v = k.pt.y;
  o.ur = kf.features->u_right[static_cast<std::size_t>(index)];
  o.sqrt_info = std::sqrt(static_cast<double>(ctx.scales.inv_sigma2[static_cast<std::size_t>(k.octave)]));
  o.fx = ctx.camera.fx;
  o.fy = ctx.camera.fy;
  o.cx = ctx.camera.cx;
  o.cy = ctx.camera.cy;
  o.bf = ctx.camera.bf;
  return o;
}

double threshold(const detail::BaEdge& e) { return e.obs.ur >= 0 ? kChi2Stereo : kChi2Mono; }

// chi-square of an edge at the current parameters, +inf behind the camera.
double chi2(const detail::BaEdge& e, const detail::BaKeyFrame& k, const detail::BaPoint& p) {
  const Eigen::Vector3d y = k.T0 * Eigen::Vector3d(p.X[0], p.X[1], p.X[2]);
  const double yy[3] = {y.x(), y.y(), y.z()};
  double pc[3];
  ceres::AngleAxisRotatePoint(k.update.data(), yy, pc);
  if (pc[2] + k.update[5] <= 0) return HUGE_VAL;
  double r[3] = {0, 0, 0};
  const bool stereo = e.obs.ur >= 0;
  detail::residuals(e.obs, yy, k.update.data(), r, stereo);
  return r[0] * r[0] + r[1] * r[1] + (stereo ? r[2] * r[2] : 0.0);
}

}  // namespace

LocalBundleAdjustment::LocalBundleAdjustment(KeyFrame* keyframe) {
  const std::uint64_t mark = keyframe->id;
  std::vector<KeyFrame*> local{keyframe};
  keyframe->ba_local_kf = mark;
  for (KeyFrame* kf : keyframe->covisibles()) {
    if (kf->bad) continue;
    kf->ba_local_kf = mark;
    local.push_back(kf);
  }
  std::vector<MapPoint*> points;
  for (KeyFrame* kf : local)
    for (MapPoint* p : kf->points)
      if (p && !p->bad && p->ba_local_kf != mark) {
        p->ba_local_kf = mark;
        points.push_back(p);
      }
  std::vector<KeyFrame*> fixed;
  for (MapPoint* p : points)
    for (const auto& [kf, index] : p->observations())
      if (kf->ba_local_kf != mark && kf->ba_fixed_kf != mark) {
        kf->ba_fixed_kf = mark;
        if (!kf->bad) fixed.push_back(kf);
      }
  std::map<const KeyFrame*, int> slot;  // lookup only, never iterated
  for (KeyFrame* kf : local) {
    slot[kf] = static_cast<int>(kfs_.size());
    kfs_.push_back({kf, kf->T_cw, {}, kf->is_root});
  }
  n_local_ = static_cast<int>(kfs_.size());
  for (KeyFrame* kf : fixed) {
    slot[kf] = static_cast<int>(kfs_.size());
    kfs_.push_back({kf, kf->T_cw, {}, true});
  }
  for (MapPoint* p : points) {
    const int pi = static_cast<int>(points_.size());
    points_.push_back({p, {p->position.x(), p->position.y(), p->position.z()}});
    for (const auto& [kf, index] : p->observations()) {
      const auto it = slot.find(kf);
      if (kf->bad || it == slot.end()) continue;
      edges_.push_back({it->second, pi, index, observation(*kf, index)});
    }
  }
}

void LocalBundleAdjustment::solve() {
  if (edges_.empty()) return;
  bool any_free = false;
  for (const auto& k : kfs_) any_free = any_free || !k.fixed;
  const auto run = [&](bool robust, int iterations) {
    ceres::Problem problem;
    auto* ordering = new ceres::ParameterBlockOrdering;
    for (auto& p : points_) {
      problem.AddParameterBlock(p.X.data(), 3);
      ordering->AddElementToGroup(p.X.data(), 0);
    }
    for (auto& k : kfs_) {
      problem.AddParameterBlock(k.update.data(), 6);
      ordering->AddElementToGroup(k.update.data(), 1);
      if (k.fixed) problem.SetParameterBlockConstant(k.update.data());
    }
    for (const auto& e : edges_) {
      if (e.outlier) continue;
      const detail::BaKeyFrame& k = kfs_[static_cast<std::size_t>(e.kf)];
      detail::PosePointCost cost{e.obs, {}, {}, e.obs.ur >= 0};
      for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) cost.R0[3 * r + c] = k.T0.R(r, c);
        cost.t0[r] = k.T0.t(r);
      }
      ceres::LossFunction* loss = robust ? new ceres::HuberLoss(std::sqrt(threshold(e))) : nullptr;
      double* pose = kfs_[static_cast<std::size_t>(e.kf)].update.data();
      double* X = points_[static_cast<std::size_t>(e.point)].X.data();
      if (cost.stereo)
        problem.AddResidualBlock(new ceres::AutoDiffCostFunction<detail::PosePointCost, 3, 6, 3>(new detail::PosePointCost(cost)), loss, pose, X);
      else
        problem.AddResidualBlock(new ceres::AutoDiffCostFunction<detail::PosePointCost, 2, 6, 3>(new detail::PosePointCost(cost)), loss, pose, X);
    }
    ceres::Solver::Options options;
    options.linear_solver_type = ceres::IsSparseLinearAlgebraLibraryTypeAvailable(ceres::SUITE_SPARSE) ||
                                         ceres::IsSparseLinearAlgebraLibraryTypeAvailable(ceres::EIGEN_SPARSE)
                                     ? ceres::SPARSE_SCHUR
                                     : ceres::DENSE_SCHUR;
    options.linear_solver_ordering.reset(ordering);
    options.max_num_iterations = iterations;
    options.num_threads = 1;
    options.logging_type = ceres::SILENT;
    ceres::Solver::Summary summary;
    ceres::Solve(options, &problem, &summary);
  };
  if (!any_free && points_.empty()) return;
  run(true, 5);
  for (auto& e : edges_)
    e.outlier = chi2(e, kfs_[static_cast<std::size_t>(e.kf)], points_[static_cast<std::size_t>(e.point)]) > threshold(e);
  run(false, 10);
  for (auto& e : edges_)
    e.outlier = chi2(e, kfs_[static_cast<std::size_t>(e.kf)], points_[static_cast<std::size_t>(e.point)]) > threshold(e);
}

int LocalBundleAdjustment::apply(const ScaleTables& scales) {
  int erased = 0;
  for (const auto& e : edges_) {
    if (!e.outlier) continue;
    KeyFrame* kf = kfs_[static_cast<std::size_t>(e.kf)].kf;
    MapPoint* p = points_[static_cast<std::size_t>(e.point)].point;
    if (p->bad || kf->bad || p->index_in(kf) != e.index) continue;
    kf->erase_point(e.index);
    p->erase_observation(kf);
    ++erased;
  }
  for (const auto& k : kfs_) {
    if (k.fixed || k.kf->bad) continue;
    k.kf->T_cw = apply_left_update(k.T0, {k.update[0], k.update[1], k.update[2]}, {k.update[3], k.update[4], k.update[5]});
  }
  for (const auto& p : points_) {
    if (p.point->bad) continue;
    p.point->position = Eigen::Vector3d(p.X[0], p.X[1], p.X[2]);
    p.point->update_normal_and_depth(scales);
  }
  return erased;
}

}  // namespace orbgpu::slam
