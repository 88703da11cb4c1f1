#include "loop_correction.hpp"

#include <chrono>
#include <cmath>
#include <set>
#include <stdexcept>

#include "orbgpu/slam/map_point.hpp"
#include "orbgpu/slam/orb_matcher.hpp"

namespace orbgpu::slam::detail {

namespace {

// ORB-SLAM's SearchAndFuse window for the loop group's points (pixels x scale).
constexpr double kFuseWindow = 4.0;

// The rotation about the world's z axis (gravity) nearest in yaw to R.
Eigen::Matrix3d yaw_only(const Eigen::Matrix3d& R) {
  const double yaw = std::atan2(R(1, 0), R(0, 0));
  Eigen::Matrix3d Rz = Eigen::Matrix3d::Identity();
  Rz << std::cos(yaw), -std::sin(yaw), 0, std::sin(yaw), std::cos(yaw), 0, 0, 0, 1;
  return Rz;
}

}  // namespace

LoopCorrection correct_loop(Map& map, KeyFrame& current, const LoopMatch& match, bool four_dof) {
  if (!match.accepted || !match.loop) throw std::invalid_argument("correct_loop: the loop was not accepted");
  KeyFrame& loop = *match.loop;
  LoopCorrection out;
  auto step_start = std::chrono::steady_clock::now();
  const auto step_ms = [&step_start] {
    const auto now = std::chrono::steady_clock::now();
    const double ms = std::chrono::duration<double, std::milli>(now - step_start).count();
    step_start = now;
    return ms;
  };
  current.update_connections();

  Rigid3 T_new_old = match.T_cw.inverse() * current.T_cw;
  if (four_dof) T_new_old.R = yaw_only(T_new_old.R);
  const Rigid3 T_old_new = T_new_old.inverse();
  out.T_new_old = T_new_old;

  std::vector<KeyFrame*> group{&current};
  for (KeyFrame* kf : current.covisibles())
    if (!kf->bad) group.push_back(kf);
  const std::set<KeyFrame*, ById<KeyFrame>> members(group.begin(), group.end());
  std::map<KeyFrame*, std::vector<KeyFrame*>, ById<KeyFrame>> neighbours_before;

  std::set<MapPoint*, ById<MapPoint>> moved;
  for (KeyFrame* kf : group) {
    out.graph.non_corrected[kf] = kf->T_cw;
    kf->T_cw = kf->T_cw * T_old_new;
    out.graph.corrected[kf] = kf->T_cw;
    if (kf->has_nav) {
      kf->nav.v_wb = T_new_old.R * kf->nav.v_wb;
      set_body_pose(kf->nav, kf->T_cw, kf->ctx->imu.T_bc);
    }
    for (MapPoint* p : kf->points)
      if (p && !p->bad && moved.insert(p).second) {
        p->position = T_new_old * p->position;
        // The essential graph moves points with their reference keyframe: a moved point must
        // not be moved again with an old one's.
        if (!members.count(p->reference)) p->reference = kf;
      }
  }
  for (MapPoint* p : moved) p->update_normal_and_depth(current.ctx->scales);
  out.move_ms = step_ms();

  // The verified matches: the loop's point takes the place of the current keyframe's.
  for (std::size_t j = 0; j < match.matches.size() && j < current.points.size(); ++j) {
    MapPoint* loop_point = match.matches[j];
    if (!loop_point) continue;
    loop_point = loop_point->resolve();
    if (loop_point->bad) continue;
    MapPoint* own = current.points[j];
    if (own == loop_point) continue;
    if (own && !own->bad) {
      own->replace(loop_point);
      ++out.fused;
    } else if (!loop_point->is_in(&current)) {
      current.add_point(loop_point, static_cast<int>(j));
      loop_point->add_observation(&current, static_cast<int>(j));
      loop_point->compute_distinctive_descriptor();
    }
  }

  out.merge_ms = step_ms();

  for (KeyFrame* kf : group) neighbours_before[kf] = kf->covisibles();
  // The points the loop side sees, fused into every keyframe of the corrected group.
  std::vector<MapPoint*> loop_points;
  std::set<MapPoint*, ById<MapPoint>> seen;
  std::vector<KeyFrame*> loop_group{&loop};
  for (KeyFrame* kf : loop.covisibles())
    if (!kf->bad) loop_group.push_back(kf);
  for (const KeyFrame* kf : loop_group)
    for (MapPoint* p : kf->points)
      if (p && !p->bad && seen.insert(p).second) loop_points.push_back(p);
  const double gather_ms = step_ms();
  for (KeyFrame* kf : group) out.fused += fuse(*kf, loop_points, kFuseWindow);
  out.fuse_ms = step_ms();

  // New links: those the fusion created, to keyframes outside the group.
  for (KeyFrame* kf : group) {
    kf->update_connections();
    std::set<KeyFrame*, ById<KeyFrame>> links;
    const std::vector<KeyFrame*>& before = neighbours_before[kf];
    const std::set<KeyFrame*, ById<KeyFrame>> old_links(before.begin(), before.end());
    for (KeyFrame* other : kf->covisibles())
      if (!other->bad && !members.count(other) && !old_links.count(other)) links.insert(other);
    if (!links.empty()) out.graph.new_connections[kf] = std::move(links);
  }
  out.connections_ms = gather_ms + step_ms();
  current.loop_edges.insert(&loop);
  loop.loop_edges.insert(&current);
  out.graph.loop_kf = &loop;
  out.graph.current_kf = &current;
  out.graph.four_dof = four_dof;
  map.bump_epoch();
  return out;
}

}  // namespace orbgpu::slam::detail
