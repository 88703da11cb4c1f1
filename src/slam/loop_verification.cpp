#include "loop_verification.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "orbgpu/place/rigid_alignment.hpp"
#include "orbgpu/slam/map_point.hpp"
#include "orbgpu/slam/orb_matcher.hpp"
#include "orbgpu/slam/pose_optimizer.hpp"
#include "orbgpu/slam/so3.hpp"

namespace orbgpu::slam::detail {

namespace {

// Sim3Solver's inlier bound: chi-square 95 % for 2 DoF times the octave's sigma^2.
constexpr double kChi2Ransac = 9.21;

place::PinholeCamera pinhole(const StereoCamera& c) { return {c.fx, c.fy, c.cx, c.cy}; }

Eigen::Vector2d pixel(const KeyFrame& kf, int i) {
  const cv::KeyPoint& k = kf.features->keys[static_cast<std::size_t>(i)];
  return {k.pt.x, k.pt.y};
}

double max_error(const KeyFrame& kf, int i) {
  const int octave = kf.features->keys[static_cast<std::size_t>(i)].octave;
  return kChi2Ransac * kf.ctx->scales.sigma2[static_cast<std::size_t>(octave)];
}

std::set<const MapPoint*, ById<MapPoint>> matched_points(const Frame& frame) {
  std::set<const MapPoint*, ById<MapPoint>> found;
  for (const MapPoint* p : frame.points)
    if (p) found.insert(p);
  return found;
}

void drop_outliers(Frame& frame) {
  for (std::size_t i = 0; i < frame.points.size(); ++i)
    if (frame.outlier[i]) {
      frame.points[i] = nullptr;
      frame.outlier[i] = 0;
    }
}

}  // namespace

std::vector<KeyFrame*> verification_group(KeyFrame& candidate) {
  std::vector<KeyFrame*> group{&candidate};
  for (KeyFrame* kf : candidate.covisibles())
    if (!kf->bad) group.push_back(kf);
  return group;
}

std::vector<const KeyFrame*> confirming_neighbours(const KeyFrame& current, int n) {
  std::vector<const KeyFrame*> out;
  for (const KeyFrame* kf : current.best_covisibles(n))
    if (!kf->bad) out.push_back(kf);
  return out;
}

LoopMatch verify_loop(const KeyFrame& current, KeyFrame& candidate, const LoopVerificationParams& params) {
  return verify_loop(current, candidate, verification_group(candidate),
                     confirming_neighbours(current, params.confirming_neighbours), params);
}

int confirm_loop(const KeyFrame& current, const Rigid3& corrected_T_cw, const std::vector<KeyFrame*>& group,
                 const std::vector<const KeyFrame*>& neighbours, const LoopVerificationParams& params) {
  int confirmed = 0;
  for (const KeyFrame* kf : neighbours) {
    if (confirmed >= params.min_confirmations) break;
    Frame frame(kf->frame_id, kf->timestamp_ns, kf->ctx, kf->features);
    frame.T_cw = kf->T_cw * current.T_cw.inverse() * corrected_T_cw;
    int matched = 0;
    for (const KeyFrame* loop_kf : group)
      matched += search_by_projection(frame, *loop_kf, matched_points(frame), params.projection_window,
                                      params.projection_max_distance);
    if (matched < params.min_confirming_inliers) continue;
    if (optimize_pose(frame) >= params.min_confirming_inliers) ++confirmed;
  }
  return confirmed;
}

LoopMatch verify_loop(const KeyFrame& current, KeyFrame& candidate, const std::vector<KeyFrame*>& group,
                      const std::vector<const KeyFrame*>& neighbours, const LoopVerificationParams& params) {
  LoopMatch match;
  match.loop = &candidate;
  // The current keyframe as a frame, to reuse the relocalizer's matching and pose optimization.
  Frame frame(current.frame_id, current.timestamp_ns, current.ctx, current.features);
  match.bow_matches = search_by_bow(candidate, current.feature_vector, frame, params.bow_nn_ratio);
  if (match.bow_matches < params.min_bow_matches) return match;

  // Both sides of each match in their camera's coordinates: the loop point from the map, the
  // current keypoint from its own map point or, without one, its stereo depth.
  std::vector<Eigen::Vector3d> in_loop, in_current;
  std::vector<int> keypoint;
  place::ReprojectionInlierTest test{pinhole(candidate.ctx->camera), pinhole(current.ctx->camera), {}, {}, {}, {}};
  for (int j = 0; j < frame.size(); ++j) {
    const MapPoint* p = frame.points[static_cast<std::size_t>(j)];
    if (!p) continue;
    const int i = p->index_in(&candidate);
    if (i < 0) continue;
    const MapPoint* own = current.points[static_cast<std::size_t>(j)];
    Eigen::Vector3d x2;
    if (own && !own->bad) {
      x2 = current.T_cw * own->position;
    } else if (current.features->depth[static_cast<std::size_t>(j)] > 0) {
      const cv::KeyPoint& k = current.features->keys[static_cast<std::size_t>(j)];
      x2 = current.ctx->camera.unproject(k.pt.x, k.pt.y, current.features->depth[static_cast<std::size_t>(j)]);
    } else {
      continue;
    }
    in_loop.push_back(candidate.T_cw * p->position);
    in_current.push_back(x2);
    keypoint.push_back(j);
    test.pixels1.push_back(pixel(candidate, i));
    test.pixels2.push_back(pixel(current, j));
    test.max_squared_error1.push_back(max_error(candidate, i));
    test.max_squared_error2.push_back(max_error(current, j));
  }
  if (static_cast<int>(in_loop.size()) < params.min_ransac_inliers) return match;
  place::RansacParams ransac;
  ransac.estimate_scale = false;
  ransac.max_iterations = params.ransac_iterations;
  ransac.min_inliers = static_cast<std::size_t>(params.min_ransac_inliers);
  ransac.seed = params.seed;
  const place::RansacAlignment aligned = place::ransac_alignment(in_loop, in_current, test, ransac);
  match.ransac_inliers = static_cast<int>(aligned.inlier_count);
  if (!aligned.found) return match;

  // T12 maps the current camera into the loop camera: the current pose in the loop's world is
  // T21 * T_loop_w.
  const Rigid3 T12{aligned.transform.rotation, aligned.transform.translation};
  std::vector<MapPoint*> inlier_points(frame.points.size(), nullptr);
  for (std::size_t k = 0; k < keypoint.size(); ++k)
    if (aligned.inliers[k]) inlier_points[static_cast<std::size_t>(keypoint[k])] = frame.points[static_cast<std::size_t>(keypoint[k])];
  frame.points = inlier_points;
  std::fill(frame.outlier.begin(), frame.outlier.end(), 0);
  frame.T_cw = T12.inverse() * candidate.T_cw;
  if (optimize_pose(frame) < params.min_ransac_inliers) return match;
  drop_outliers(frame);

  // Guided matching: the points of the candidate and its covisible keyframes, projected with
  // the refined pose; then the pose once more over all matches.
  for (const KeyFrame* kf : group)
    search_by_projection(frame, *kf, matched_points(frame), params.projection_window, params.projection_max_distance);
  match.inliers = optimize_pose(frame);
  drop_outliers(frame);
  match.T_cw = frame.T_cw;
  match.matches = frame.points;
  if (match.inliers < params.min_inliers) return match;
  match.confirmations = confirm_loop(current, match.T_cw, group, neighbours, params);
  match.accepted = match.confirmations >= params.min_confirmations;
  match.lacks_only_confirmation = !match.accepted;
  return match;
}

double travelled_distance(const Map& map, std::uint64_t from, std::uint64_t to) {
  double total = 0;
  const KeyFrame* previous = nullptr;
  for (const KeyFrame* kf : map.keyframes()) {
    if (kf->bad || kf->id < from || kf->id > to) continue;
    if (previous) total += (kf->T_cw.centre() - previous->T_cw.centre()).norm();
    previous = kf;
  }
  return total;
}

bool plausible_correction(const Map& map, const KeyFrame& current, const KeyFrame& loop, const Rigid3& corrected_T_cw,
                          const CorrectionGate& gate) {
  const double jump = (corrected_T_cw.centre() - current.T_cw.centre()).norm();
  return jump <= gate.base_m + gate.fraction * travelled_distance(map, loop.id, current.id);
}

double correction_tilt(const Rigid3& current_T_cw, const Rigid3& corrected_T_cw) {
  // Old world -> corrected world: a point keeps its place in the current camera.
  const Eigen::Matrix3d R = corrected_T_cw.R.transpose() * current_T_cw.R;
  const Eigen::Vector3d phi = so3_log(R);
  return std::max(std::abs(phi.x()), std::abs(phi.y()));
}

}  // namespace orbgpu::slam::detail
