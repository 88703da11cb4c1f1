#include "orbgpu/slam/relocalizer.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>
#include <vector>

#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>

#include "map_covisibility.hpp"
#include "orbgpu/slam/keyframe.hpp"
#include "orbgpu/slam/map_point.hpp"
#include "orbgpu/slam/orb_matcher.hpp"
#include "orbgpu/slam/pose_optimizer.hpp"

namespace orbgpu::slam {

namespace {

void clear_matches(Frame& frame) {
  std::fill(frame.points.begin(), frame.points.end(), nullptr);
  std::fill(frame.outlier.begin(), frame.outlier.end(), 0);
}

void drop_outliers(Frame& frame) {
  for (std::size_t i = 0; i < frame.points.size(); ++i)
    if (frame.outlier[i]) {
      frame.points[i] = nullptr;
      frame.outlier[i] = 0;
    }
}

std::set<const MapPoint*, ById<MapPoint>> matched_points(const Frame& frame) {
  std::set<const MapPoint*, ById<MapPoint>> found;
  for (const MapPoint* p : frame.points)
    if (p) found.insert(p);
  return found;
}

}  // namespace

Relocalizer::Relocalizer(Map& map, std::shared_ptr<const place::Vocabulary> vocabulary, RelocalizationParams params)
    : map_(map),
      vocabulary_(std::move(vocabulary)),
      params_(params),
      database_(vocabulary_ ? vocabulary_->word_count() : 0) {
  if (!vocabulary_) throw std::invalid_argument("Relocalizer: the vocabulary is null");
}

void Relocalizer::add(KeyFrame& kf) {
  place::BowTransform t = vocabulary_->transform(kf.features->descriptors, kFeatureVectorLevelsUp);
  kf.bow = std::move(t.bow);
  kf.feature_vector = std::move(t.features);
  database_.add(kf.id, kf.bow);
  keyframes_.push_back(&kf);
}

void Relocalizer::clear() {
  for (const KeyFrame* kf : keyframes_) database_.erase(kf->id);
  keyframes_.clear();
}

void Relocalizer::drop_bad_keyframes() {
  std::vector<KeyFrame*> kept;
  kept.reserve(keyframes_.size());
  for (KeyFrame* kf : keyframes_) {
    if (kf->bad) database_.erase(kf->id);
    else kept.push_back(kf);
  }
  keyframes_ = std::move(kept);
}

bool Relocalizer::relocalize(Frame& frame) {
  drop_bad_keyframes();
  clear_matches(frame);
  if (database_.size() == 0 || frame.size() == 0) return false;
  const place::BowTransform query = vocabulary_->transform(frame.features->descriptors, kFeatureVectorLevelsUp);
  const detail::MapCovisibility graph(map_);
  std::vector<place::KeyframeId> order;
  if (global_candidates_)
    for (const place::KeyframeId id : global_candidates_(frame))
      if (database_.contains(id) && !map_.all_keyframes().at(id)->bad) order.push_back(id);
  for (const place::PlaceCandidate& c : database_.relocalization_candidates(query.bow, graph))
    if (std::find(order.begin(), order.end(), c.id) == order.end()) order.push_back(c.id);
  for (const place::KeyframeId id : order) {
    KeyFrame& candidate = *map_.all_keyframes().at(id);
    if (relocalize_against(candidate, query.features, frame)) {
      frame.reference = &candidate;
      return true;
    }
    clear_matches(frame);
  }
  return false;
}

bool Relocalizer::relocalize_against(KeyFrame& candidate, const place::FeatureVector& features, Frame& frame) const {
  clear_matches(frame);
  const int n = search_by_bow(candidate, features, frame, params_.bow_nn_ratio);
  if (n < params_.min_bow_matches) return false;

  std::vector<cv::Point3d> object;
  std::vector<cv::Point2d> image;
  std::vector<int> keypoint;
  for (int i = 0; i < frame.size(); ++i) {
    const MapPoint* p = frame.points[static_cast<std::size_t>(i)];
    if (!p) continue;
    object.emplace_back(p->position.x(), p->position.y(), p->position.z());
    const cv::Point2f& pt = frame.features->keys[static_cast<std::size_t>(i)].pt;
    image.emplace_back(pt.x, pt.y);
    keypoint.push_back(i);
  }
  const StereoCamera& cam = frame.ctx->camera;
  const cv::Matx33d K(cam.fx, 0, cam.cx, 0, cam.fy, cam.cy, 0, 0, 1);
  cv::Mat rvec, tvec;
  std::vector<int> inliers;
  // OpenCV's RANSAC seeds its own generator with a fixed value: the result depends on the input only.
  const bool solved = cv::solvePnPRansac(object, image, K, cv::noArray(), rvec, tvec, false, params_.ransac_iterations,
                                         static_cast<float>(std::sqrt(kChi2Mono)), params_.ransac_confidence, inliers,
                                         cv::SOLVEPNP_EPNP);
  // ORB-SLAM's PnP solver asks for 10 inliers and half of the matches.
  const std::size_t needed = std::max<std::size_t>(10, (object.size() + 1) / 2);
  if (!solved || inliers.size() < needed) return false;

  cv::Mat R_cv;
  cv::Rodrigues(rvec, R_cv);
  Eigen::Matrix3d R;
  Eigen::Vector3d t;
  cv::cv2eigen(R_cv, R);
  cv::cv2eigen(tvec, t);
  frame.T_cw = Rigid3{R, t};
  std::vector<MapPoint*> matched(frame.points);
  clear_matches(frame);
  for (const int k : inliers) {
    const auto i = static_cast<std::size_t>(keypoint[static_cast<std::size_t>(k)]);
    frame.points[i] = matched[i];
  }

  int good = optimize_pose(frame);
  if (good < 10) return false;
  drop_outliers(frame);
  if (good < params_.min_inliers) {
    // Few inliers: more matches by projection in a wide window, then a narrow one.
    int added = search_by_projection(frame, candidate, matched_points(frame), 10.0, 100);
    if (good + added >= params_.min_inliers) {
      good = optimize_pose(frame);
      if (good > 30 && good < params_.min_inliers) {
        added = search_by_projection(frame, candidate, matched_points(frame), 3.0, 64);
        if (good + added >= params_.min_inliers) good = optimize_pose(frame);
      }
      drop_outliers(frame);
    }
  }
  return good >= params_.min_inliers;
}

}  // namespace orbgpu::slam
