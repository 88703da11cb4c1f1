#include "orbgpu/slam/pose_optimizer.hpp"

#include <cmath>
#include <vector>

#include <ceres/ceres.h>

#include "orbgpu/slam/map_point.hpp"
#include "orbgpu/slam/reprojection_cost.hpp"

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

  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_QR;
  options.max_num_iterations = 10;
  options.num_threads = 1;
  options.logging_type = ceres::SILENT;
  options.minimizer_progress_to_stdout = false;

  std::vector<char> is_outlier(edges.size(), 0);
  int n_bad = 0;
  for (int round = 0; round < 4; ++round) {
    double pose[6] = {0, 0, 0, 0, 0, 0};
    ceres::Problem::Options popts;
    ceres::Problem problem(popts);
    problem.AddParameterBlock(pose, 6);
    int active = 0;
    for (std::size_t e = 0; e < edges.size(); ++e) {
      if (is_outlier[e]) continue;
      const Eigen::Vector3d y = frame.T_cw * edges[e].X;
      const bool stereo = edges[e].obs.ur >= 0;
      ceres::LossFunction* loss =
          round < 2 ? new ceres::HuberLoss(std::sqrt(stereo ? kChi2Stereo : kChi2Mono)) : nullptr;
      detail::PoseOnlyCost cost{edges[e].obs, {y.x(), y.y(), y.z()}, stereo};
      if (stereo)
        problem.AddResidualBlock(new ceres::AutoDiffCostFunction<detail::PoseOnlyCost, 3, 6>(new detail::PoseOnlyCost(cost)), loss, pose);
      else
        problem.AddResidualBlock(new ceres::AutoDiffCostFunction<detail::PoseOnlyCost, 2, 6>(new detail::PoseOnlyCost(cost)), loss, pose);
      ++active;
    }
    if (active < 10) break;
    ceres::Solver::Summary summary;
    ceres::Solve(options, &problem, &summary);
    frame.T_cw = apply_left_update(frame.T_cw, {pose[0], pose[1], pose[2]}, {pose[3], pose[4], pose[5]});
    n_bad = 0;
    for (std::size_t e = 0; e < edges.size(); ++e) {
      const double c = chi2(edges[e], frame.T_cw);
      const bool bad = c > (edges[e].obs.ur >= 0 ? kChi2Stereo : kChi2Mono);
      is_outlier[e] = bad ? 1 : 0;
      n_bad += bad ? 1 : 0;
    }
  }
  for (std::size_t e = 0; e < edges.size(); ++e) frame.outlier[static_cast<std::size_t>(edges[e].index)] = is_outlier[e];
  return static_cast<int>(edges.size()) - n_bad;
}

}  // namespace orbgpu::slam
