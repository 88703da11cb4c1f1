#include "orbgpu/slam/pose_optimizer.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <ceres/ceres.h>

#include "orbgpu/slam/map_point.hpp"
#include "reprojection_cost.hpp"

namespace orbgpu::slam {

namespace {

struct Edge {
  int index;
  detail::Observation obs;
  Eigen::Vector3d X;
};

double chi2(const Edge& e, const Rigid3& T) {
  const Eigen::Vector3d p = T * e.X;
  const double pose[6] = {0, 0, 0, 0, 0, 0};
  double r[3] = {0, 0, 0};
  const double y[3] = {p.x(), p.y(), p.z()};
  const bool stereo = e.obs.ur >= 0;
  detail::residuals(e.obs, y, pose, r, stereo);
  if (p.z() <= 0) return 1e30;
  return r[0] * r[0] + r[1] * r[1] + (stereo ? r[2] * r[2] : 0.0);
}

// The residual of one match against the pose (R0, t0) of the current round updated by `pose`;
// an observation classified as outlier contributes a zero residual (and no Jacobian).
struct RoundCost {
  detail::Observation obs;
  Eigen::Vector3d X;
  const Rigid3* base;
  const char* outlier;
  bool stereo;
  template <class T>
  bool operator()(const T* pose, T* r) const {
    if (*outlier) {
      for (int k = 0; k < (stereo ? 3 : 2); ++k) r[k] = T(0.0);
      return true;
    }
    const Eigen::Vector3d y = *base * X;
    const T yy[3] = {T(y.x()), T(y.y()), T(y.z())};
    detail::residuals(obs, yy, pose, r, stereo);
    return true;
  }
};

}  // namespace

int optimize_pose(Frame& frame) {
  const FrameContext& ctx = *frame.ctx;
  const FrameFeatures& f = *frame.features;
  std::vector<Edge> edges;
  for (int i = 0; i < frame.size(); ++i) {
    const MapPoint* p = frame.points[static_cast<std::size_t>(i)];
    if (!p) continue;
    frame.outlier[static_cast<std::size_t>(i)] = 0;
    const cv::KeyPoint& k = f.keys[static_cast<std::size_t>(i)];
    detail::Observation o;
    o.u = k.pt.x;
    o.v = k.pt.y;
    o.ur = f.u_right[static_cast<std::size_t>(i)];
    o.sqrt_info = std::sqrt(static_cast<double>(ctx.scales.inv_sigma2[static_cast<std::size_t>(k.octave)]));
    o.fx = ctx.camera.fx;
    o.fy = ctx.camera.fy;
    o.cx = ctx.camera.cx;
    o.cy = ctx.camera.cy;
    o.bf = ctx.camera.bf;
    edges.push_back({i, o, p->position});
  }
  if (edges.size() < 3) return 0;

  // One problem for the four rounds: each round re-linearizes around the pose so far (base),
  // switches outliers off and, from the third round on, drops the Huber cost.
  Rigid3 base = frame.T_cw;
  double pose[6] = {0, 0, 0, 0, 0, 0};
  std::vector<char> is_outlier(edges.size(), 0);
  std::vector<ceres::LossFunctionWrapper*> losses;
  ceres::Problem problem;
  problem.AddParameterBlock(pose, 6);
  for (std::size_t e = 0; e < edges.size(); ++e) {
    const bool stereo = edges[e].obs.ur >= 0;
    auto* loss = new ceres::LossFunctionWrapper(new ceres::HuberLoss(std::sqrt(stereo ? kChi2Stereo : kChi2Mono)),
                                                ceres::TAKE_OWNERSHIP);
    losses.push_back(loss);
    auto* cost = new RoundCost{edges[e].obs, edges[e].X, &base, &is_outlier[e], stereo};
    if (stereo)
      problem.AddResidualBlock(new ceres::AutoDiffCostFunction<RoundCost, 3, 6>(cost), loss, pose);
    else
      problem.AddResidualBlock(new ceres::AutoDiffCostFunction<RoundCost, 2, 6>(cost), loss, pose);
  }
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_QR;
  options.max_num_iterations = 10;
  options.num_threads = 1;
  options.logging_type = ceres::SILENT;
  options.minimizer_progress_to_stdout = false;

  int n_bad = 0;
  for (int round = 0; round < 4; ++round) {
    if (static_cast<int>(edges.size()) - n_bad < 10) break;
    if (round == 2)
      for (auto* loss : losses) loss->Reset(nullptr, ceres::TAKE_OWNERSHIP);
    std::fill(pose, pose + 6, 0.0);
    ceres::Solver::Summary summary;
    ceres::Solve(options, &problem, &summary);
    base = apply_left_update(base, {pose[0], pose[1], pose[2]}, {pose[3], pose[4], pose[5]});
    n_bad = 0;
    for (std::size_t e = 0; e < edges.size(); ++e) {
      const bool bad = chi2(edges[e], base) > (edges[e].obs.ur >= 0 ? kChi2Stereo : kChi2Mono);
      is_outlier[e] = bad ? 1 : 0;
      n_bad += bad ? 1 : 0;
    }
  }
  frame.T_cw = base;
  for (std::size_t e = 0; e < edges.size(); ++e) frame.outlier[static_cast<std::size_t>(edges[e].index)] = is_outlier[e];
  return static_cast<int>(edges.size()) - n_bad;
}

}  // namespace orbgpu::slam
