#include "orbgpu/slam/tracker.hpp"

#include <algorithm>
#include <map>
#include <utility>

#include "orbgpu/slam/keyframe_decision.hpp"
#include "orbgpu/slam/orb_matcher.hpp"
#include "inertial_pose_terms.hpp"
#include "orbgpu/slam/pose_optimizer.hpp"
#include "pose_terms.hpp"

namespace orbgpu::slam {

namespace {

// Indices of keypoints with stereo depth, nearest first (ties by index).
std::vector<int> by_depth(const FrameFeatures& f) {
  std::vector<std::pair<float, int>> d;
  for (int i = 0; i < f.size(); ++i)
    if (f.depth[static_cast<std::size_t>(i)] > 0) d.emplace_back(f.depth[static_cast<std::size_t>(i)], i);
  std::sort(d.begin(), d.end());
  std::vector<int> out;
  for (const auto& [depth, i] : d) out.push_back(i);
  return out;
}

}  // namespace

std::string to_string(TrackingState state) {
  switch (state) {
    case TrackingState::NotInitialized: return "not_initialized";
    case TrackingState::Ok: return "ok";
    case TrackingState::RecentlyLost: return "recently_lost";
    case TrackingState::Lost: return "lost";
    case TrackingState::Relocalizing: return "relocalizing";
  }
  return "?";
}

void Tracker::reset() {
  state_ = TrackingState::NotInitialized;
  prior_ = std::make_unique<ConstantVelocityPrior>();
  imu_initialized_ = false;
  since_keyframe_.reset();
  chain_broken_ = false;
  reference_ = nullptr;
  last_keyframe_ = nullptr;
  loaded_chain_end_ = nullptr;
  local_keyframes_.clear();
  local_points_.clear();
  temporary_points_.clear();
  relocalized_ = false;
  nav_lost_ = false;
  if (relocalizer_) relocalizer_->clear();
  map_.clear_active();
}

void Tracker::start_in_loaded_map(bool localization_only) {
  state_ = TrackingState::Relocalizing;
  lost_since_next_frame_ = true;
  localization_only_ = localization_only;
  loaded_chain_end_ = map_.keyframes().empty() ? nullptr : *map_.keyframes().rbegin();
}

TrackResult Tracker::track(Frame frame, bool local_mapping_idle, int queued_keyframes) {
  current_ = std::move(frame);
  const TrackingState previous_state = state_;
  TrackResult result;
  if (config_.inertial && state_ != TrackingState::NotInitialized) {
    // The IMU since the last keyframe, for the inertial pose optimization and the next keyframe.
    const auto& step = current_.imu_from_last_frame;
    if (!step || step->empty()) {
      since_keyframe_.reset();
      chain_broken_ = true;
    } else if (!chain_broken_) {
      if (since_keyframe_) since_keyframe_->append(*step);
      else since_keyframe_ = std::make_unique<ImuPreintegration>(*step);
    }
    if (since_keyframe_) current_.imu_from_last_keyframe = std::make_shared<const ImuPreintegration>(*since_keyframe_);
  }
  if (state_ == TrackingState::NotInitialized) {
    current_.T_cw = last_good_pose_;
    if (initialize()) {
      result.state = state_ = TrackingState::Ok;
      result.initialized = true;
      result.new_keyframe = last_keyframe_;
      result.inliers = inliers_;
      last_good_pose_ = current_.T_cw;
      last_T_cr_ = Rigid3::identity();
      last_visual_ok_ns_ = current_.timestamp_ns;
    } else {
      result.state = TrackingState::NotInitialized;
      current_.reference = nullptr;
    }
    last_ = std::move(current_);
    return result;
  }

  // Only reached with a relocalizer: without one a loss resets the tracker.
  const bool relocalizing = state_ == TrackingState::Lost || state_ == TrackingState::Relocalizing;
  has_prediction_ = false;
  bool ok = false;
  if (relocalizing) {
    if (lost_since_next_frame_) {
      lost_since_ns_ = current_.timestamp_ns;
      lost_since_next_frame_ = false;
    }
    ok = relocalize();
    result.relocalized = ok;
  } else {
    for (auto& p : last_.points)
      if (p && p->replaced_by) p = p->resolve();
    update_last_frame();
    ok = track_motion_model();
    result.motion_model = ok;
    if (!ok) ok = track_reference_keyframe();
    current_.reference = reference_;
    if (ok) ok = track_local_map();
    // Stereo-inertial: where matching from the last frame failed, the map is searched around the
    // IMU's prediction; where that fails too, the IMU alone carries the pose for a bounded time.
    if (!ok && imu_initialized_ && has_prediction_) ok = track_from_prediction();
    if (localization_only_ && ok && inliers_ < kWeakLocalizationInliers) result.relocalized = try_relocalizing_weak_track();
  }
  temporary_points_.clear();  // current_ no longer refers to them (track_local_map drops them)
  const bool imu_carries = !ok && imu_initialized_ && has_prediction_ &&
                           static_cast<double>(current_.timestamp_ns - last_visual_ok_ns_) * 1e-9 <= config_.recently_lost_s;
  if (ok) {
    state_ = TrackingState::Ok;
    last_visual_ok_ns_ = current_.timestamp_ns;
    if (!result.relocalized) prior_->observe(last_, current_);
    if (nav_lost_ && !result.relocalized && previous_state == TrackingState::Ok) restore_nav();
    if (decide_keyframe(local_mapping_idle, queued_keyframes)) result.new_keyframe = create_keyframe();
    for (std::size_t i = 0; i < current_.points.size(); ++i)
      if (current_.points[i] && current_.outlier[i]) current_.points[i] = nullptr;
    last_good_pose_ = current_.T_cw;
    if (current_.has_nav) bias_ = current_.nav.bias;
  } else if (imu_carries) {
    state_ = TrackingState::RecentlyLost;
    current_.T_cw = predicted_T_cw_;
    current_.nav = predicted_nav_;
    current_.has_nav = true;
    current_.reference = reference_;
    for (auto& p : current_.points) p = nullptr;
    last_good_pose_ = current_.T_cw;
  } else if (relocalizing) {
    state_ = TrackingState::Relocalizing;
    for (auto& p : current_.points) p = nullptr;
    current_.reference = nullptr;
    if (!localization_only_ &&
        static_cast<double>(current_.timestamp_ns - lost_since_ns_) * 1e-9 > config_.relocalization_timeout_s) {
      state_ = TrackingState::Lost;
      result.reset_map = true;
    }
  } else {
    state_ = TrackingState::Lost;
    lost_since_ns_ = current_.timestamp_ns;
    result.reset_map = relocalizer_ == nullptr;
    for (auto& p : current_.points) p = nullptr;
  }
  result.state = state_;
  result.inliers = ok ? inliers_ : 0;
  if (current_.reference) last_T_cr_ = current_.T_cw * current_.reference->T_cw.inverse();
  last_ = std::move(current_);
  return result;
}

void Tracker::on_world_changed(const Rigid3& T_new_old, const ImuBias& bias, const KeyFrame* latest) {
  const Rigid3 T_old_new = T_new_old.inverse();
  last_.T_cw = last_.T_cw * T_old_new;
  last_good_pose_ = last_good_pose_ * T_old_new;
  last_.nav.v_wb = last_.has_nav ? Eigen::Vector3d(T_new_old.R * last_.nav.v_wb) : latest->nav.v_wb;
  last_.nav.bias = bias;
  if (last_.ctx) last_.set_nav_pose_from_camera();  // no frame yet: nothing to move (unit tests)
  last_.has_nav = true;
  bias_ = bias;
  if (since_keyframe_) since_keyframe_->reintegrate(bias);
  if (!imu_initialized_) prior_ = std::make_unique<ImuMotionPrior>();
  imu_initialized_ = true;
}

void Tracker::restore_imu_initialization(const ImuBias& bias) {
  bias_ = bias;
  prior_ = std::make_unique<ImuMotionPrior>();
  imu_initialized_ = true;
}

void Tracker::on_map_corrected(const Rigid3& T_new_old) {
  const Rigid3 T_old_new = T_new_old.inverse();
  last_.T_cw = last_.T_cw * T_old_new;
  last_good_pose_ = last_good_pose_ * T_old_new;
  if (last_.has_nav && last_.ctx) {
    last_.nav.v_wb = T_new_old.R * last_.nav.v_wb;
    last_.set_nav_pose_from_camera();
  }
}

bool Tracker::track_from_prediction() {
  current_.T_cw = predicted_T_cw_;
  current_.nav = predicted_nav_;
  current_.has_nav = true;
  std::fill(current_.points.begin(), current_.points.end(), nullptr);
  std::fill(current_.outlier.begin(), current_.outlier.end(), 0);
  current_.reference = reference_;
  return track_local_map();
}

bool Tracker::relocalize() {
  if (!relocalize_in_map()) return false;
  mark_relocalized();
  return true;
}

bool Tracker::relocalize_in_map() {
  if (!relocalizer_->relocalize(current_)) return false;
  reference_ = current_.reference;
  return track_local_map();
}

void Tracker::mark_relocalized() {
  // The motion since the last tracked frame is unknown, and so is the IMU chain across the loss.
  prior_->reset();
  since_keyframe_.reset();
  chain_broken_ = true;
  current_.has_nav = false;
  nav_lost_ = imu_initialized_;
  relocalized_ = true;
  last_relocalization_frame_id_ = current_.id;
}

bool Tracker::try_relocalizing_weak_track() {
  // Localization only, nothing new is mapped: a track holding on to few points of the wrong part
  // of the map (ORB-SLAM3's visual-odometry case there) is also relocalized, and the better
  // placement kept.
  const Frame tracked = current_;
  const int tracked_inliers = inliers_;
  KeyFrame* const tracked_reference = reference_;
  if (relocalize_in_map() && inliers_ > tracked_inliers) {
    mark_relocalized();
    return true;
  }
  current_ = tracked;
  inliers_ = tracked_inliers;
  reference_ = tracked_reference;
  return false;
}

void Tracker::restore_nav() {
  // The second frame tracked after a relocalization: the velocity of the last two camera poses
  // (their body positions) starts the IMU's predictions again; the bias is the last estimate.
  const double dt = static_cast<double>(current_.timestamp_ns - last_.timestamp_ns) * 1e-9;
  if (!(dt > 0)) return;
  NavState last_nav, nav;
  set_body_pose(last_nav, last_.T_cw, current_.ctx->imu.T_bc);
  set_body_pose(nav, current_.T_cw, current_.ctx->imu.T_bc);
  nav.v_wb = (nav.p_wb - last_nav.p_wb) / dt;
  nav.bias = bias_;
  current_.nav = nav;
  current_.has_nav = true;
  nav_lost_ = false;
}

void Tracker::optimize_current_pose() {
  const bool inertial = imu_initialized_ && last_keyframe_ && last_keyframe_->has_nav && current_.imu_from_last_keyframe &&
                        !current_.imu_from_last_keyframe->empty() && (current_.has_nav || has_prediction_);
  if (!inertial) {
    optimize_pose(current_);
    return;
  }
  const NavState start = current_.has_nav ? current_.nav : predicted_nav_;
  detail::InertialPoseTerms terms(*last_keyframe_, *current_.imu_from_last_keyframe, start, current_.ctx->imu.T_bc);
  detail::optimize_pose(current_, &terms);
}

bool Tracker::initialize() {
  const FrameFeatures& f = *current_.features;
  int stereo = 0;
  for (const float d : f.depth) stereo += d > 0 ? 1 : 0;
  if (stereo <= config_.init_min_points) return false;
  KeyFrame* kf = map_.create_keyframe(current_);
  kf->is_root = true;
  const ScaleTables& scales = current_.ctx->scales;
  for (int i = 0; i < f.size(); ++i) {
    if (f.depth[static_cast<std::size_t>(i)] <= 0) continue;
    const Eigen::Vector3d x = current_.unproject_world(i);
    MapPoint* p = map_.create_point(x, kf, f.descriptors.row(i));
    p->add_observation(kf, i);
    kf->add_point(p, i);
    p->compute_distinctive_descriptor();
    p->update_normal_and_depth(scales);
    map_.add(p);
    current_.points[static_cast<std::size_t>(i)] = p;
  }
  map_.add(kf);
  if (relocalizer_) relocalizer_->add(*kf);
  local_keyframes_ = {kf};
  local_points_ = kf->valid_points();
  reference_ = last_keyframe_ = kf;
  last_keyframe_frame_id_ = current_.id;
  since_keyframe_.reset();
  chain_broken_ = false;
  current_.reference = kf;
  prior_->reset();
  inliers_ = static_cast<int>(local_points_.size());
  return true;
}

void Tracker::update_last_frame() {
  if (last_.reference) last_.T_cw = last_T_cr_ * last_.reference->T_cw;
  if (last_.has_nav) last_.set_nav_pose_from_camera();
  if (last_keyframe_ && last_keyframe_frame_id_ == last_.id) return;
  // Visual odometry points from the last frame's stereo depth, nearest first.
  const FrameFeatures& f = *last_.features;
  int n = 0;
  for (const int i : by_depth(f)) {
    MapPoint*& p = last_.points[static_cast<std::size_t>(i)];
    if (!p || p->observation_count() < 1) {
      temporary_points_.push_back(std::make_unique<MapPoint>(0, last_.unproject_world(i), nullptr, f.descriptors.row(i)));
      p = temporary_points_.back().get();
      last_.outlier[static_cast<std::size_t>(i)] = 0;
    }
    ++n;
    if (f.depth[static_cast<std::size_t>(i)] > current_.ctx->th_depth && n > 100) break;
  }
}

int Tracker::discard_outliers() {
  int in_map = 0;
  for (std::size_t i = 0; i < current_.points.size(); ++i) {
    MapPoint* p = current_.points[i];
    if (!p) continue;
    if (current_.outlier[i]) {
      current_.points[i] = nullptr;
      current_.outlier[i] = 0;
      p->track_in_view = false;
      p->last_frame_seen = current_.id;
    } else if (p->observation_count() > 0) {
      ++in_map;
    }
  }
  return in_map;
}

bool Tracker::track_motion_model() {
  if (!prior_->predict(last_, current_)) return false;
  has_prediction_ = true;
  predicted_T_cw_ = current_.T_cw;
  predicted_nav_ = current_.nav;
  std::fill(current_.points.begin(), current_.points.end(), nullptr);
  constexpr double kTh = 7.0;
  int n = search_by_projection(current_, last_, kTh);
  if (n < 20) {
    std::fill(current_.points.begin(), current_.points.end(), nullptr);
    n = search_by_projection(current_, last_, 2 * kTh);
  }
  if (n < 20) return false;
  optimize_pose(current_);
  return discard_outliers() >= 10;
}

bool Tracker::track_reference_keyframe() {
  if (!reference_) return false;
  current_.T_cw = has_prediction_ ? predicted_T_cw_ : last_.T_cw;
  std::fill(current_.points.begin(), current_.points.end(), nullptr);
  // No vocabulary: the reference keyframe's points are searched around their projection
  // under the last pose, in a wide window with a ratio test.
  const int n = search_by_projection(current_, *reference_, 15.0, 0.7);
  if (n < 15) return false;
  optimize_pose(current_);
  return discard_outliers() >= 10;
}

void Tracker::update_local_map() {
  // Keyframes sharing points with the frame, then their best neighbours, children and parents.
  std::map<KeyFrame*, int, ById<KeyFrame>> counter;
  for (auto& p : current_.points) {
    if (!p) continue;
    if (p->bad) {
      p = nullptr;
      continue;
    }
    for (const auto& [kf, index] : p->observations()) ++counter[kf];
  }
  local_keyframes_.clear();
  KeyFrame* best = nullptr;
  int best_n = 0;
  for (const auto& [kf, n] : counter) {
    if (kf->bad) continue;
    if (n > best_n) {
      best_n = n;
      best = kf;
    }
    local_keyframes_.push_back(kf);
    kf->track_ref_frame = current_.id;
  }
  if (local_keyframes_.empty() && reference_ && !reference_->bad) {
    // Nothing matched yet (searching around the IMU's prediction): the reference's neighbourhood.
    reference_->track_ref_frame = current_.id;
    local_keyframes_.push_back(reference_);
    for (KeyFrame* n : reference_->best_covisibles(10))
      if (!n->bad && n->track_ref_frame != current_.id) {
        n->track_ref_frame = current_.id;
        local_keyframes_.push_back(n);
      }
  }
  const std::size_t direct = local_keyframes_.size();
  for (std::size_t k = 0; k < direct && local_keyframes_.size() < 80; ++k) {
    KeyFrame* kf = local_keyframes_[k];
    for (KeyFrame* n : kf->best_covisibles(10))
      if (!n->bad && n->track_ref_frame != current_.id) {
        n->track_ref_frame = current_.id;
        local_keyframes_.push_back(n);
        break;
      }
    for (KeyFrame* c : kf->children)
      if (!c->bad && c->track_ref_frame != current_.id) {
        c->track_ref_frame = current_.id;
        local_keyframes_.push_back(c);
        break;
      }
    if (kf->parent && !kf->parent->bad && kf->parent->track_ref_frame != current_.id) {
      kf->parent->track_ref_frame = current_.id;
      local_keyframes_.push_back(kf->parent);
    }
  }
  if (best) {
    reference_ = best;
    current_.reference = best;
  }
  local_points_.clear();
  for (KeyFrame* kf : local_keyframes_)
    for (MapPoint* p : kf->points)
      if (p && !p->bad && p->track_ref_frame != current_.id) {
        p->track_ref_frame = current_.id;
        local_points_.push_back(p);
      }
}

void Tracker::search_local_points() {
  for (auto& p : current_.points) {
    if (!p) continue;
    if (p->bad) {
      p = nullptr;
      continue;
    }
    ++p->visible;
    p->last_frame_seen = current_.id;
    p->track_in_view = false;
  }
  int to_match = 0;
  for (MapPoint* p : local_points_) {
    if (p->last_frame_seen == current_.id || p->bad) continue;
    if (current_.is_in_frustum(*p, 0.5)) {
      ++p->visible;
      ++to_match;
    }
  }
  if (to_match > 0) search_by_projection(current_, local_points_, 1.0, 0.8);
}

bool Tracker::track_local_map() {
  // Visual odometry matches carry no map information: they are dropped here.
  for (auto& p : current_.points)
    if (p && p->observation_count() < 1) p = nullptr;
  update_local_map();
  search_local_points();
  optimize_current_pose();
  inliers_ = 0;
  for (std::size_t i = 0; i < current_.points.size(); ++i) {
    MapPoint* p = current_.points[i];
    if (!p) continue;
    if (!current_.outlier[i]) {
      ++p->found;
      if (p->observation_count() > 0) ++inliers_;
    } else {
      current_.points[i] = nullptr;
    }
  }
  return inliers_ >= config_.local_map_min_inliers;
}

bool Tracker::decide_keyframe(bool local_mapping_idle, int queued_keyframes) const {
  if (localization_only_) return false;
  // ORB-SLAM: no keyframe for a second after a relocalization once the map has a second's worth.
  const auto max_frames = static_cast<std::uint64_t>(config_.fps);
  if (relocalized_ && current_.id < last_relocalization_frame_id_ + max_frames && map_.keyframe_count() > max_frames)
    return false;
  KeyFrameDecisionInput in;
  in.frame_id = current_.id;
  in.last_keyframe_frame_id = last_keyframe_frame_id_;
  in.max_frames = static_cast<int>(config_.fps);
  in.local_mapping_idle = local_mapping_idle;
  in.queued_keyframes = queued_keyframes;
  in.map_keyframes = static_cast<int>(map_.keyframe_count());
  in.inliers = inliers_;
  in.reference_tracked = reference_ ? reference_->tracked_points(in.map_keyframes <= 2 ? 2 : 3) : 0;
  if (config_.inertial && last_keyframe_) {
    in.inertial_period_s = config_.inertial_keyframe_period_s;
    in.seconds_since_keyframe = static_cast<double>(current_.timestamp_ns - last_keyframe_->timestamp_ns) * 1e-9;
  }
  const FrameFeatures& f = *current_.features;
  for (int i = 0; i < f.size(); ++i) {
    const float d = f.depth[static_cast<std::size_t>(i)];
    if (d <= 0 || d >= current_.ctx->th_depth) continue;
    const MapPoint* p = current_.points[static_cast<std::size_t>(i)];
    if (p && !current_.outlier[static_cast<std::size_t>(i)]) ++in.tracked_close;
    else ++in.untracked_close;
  }
  return need_new_keyframe(in);
}

KeyFrame* Tracker::create_keyframe() {
  KeyFrame* kf = map_.create_keyframe(current_);
  for (std::size_t i = 0; i < kf->points.size(); ++i)
    if (current_.outlier[i]) kf->points[i] = nullptr;
  reference_ = kf;
  current_.reference = kf;
  const FrameFeatures& f = *current_.features;
  const ScaleTables& scales = current_.ctx->scales;
  int n = 0;
  for (const int i : by_depth(f)) {
    MapPoint* p = current_.points[static_cast<std::size_t>(i)];
    const bool create = !p || current_.outlier[static_cast<std::size_t>(i)] || p->observation_count() < 1;
    if (create) {
      MapPoint* q = map_.create_point(current_.unproject_world(i), kf, f.descriptors.row(i));
      q->add_observation(kf, i);
      kf->add_point(q, i);
      q->compute_distinctive_descriptor();
      q->update_normal_and_depth(scales);
      map_.add(q);
      current_.points[static_cast<std::size_t>(i)] = q;
      current_.outlier[static_cast<std::size_t>(i)] = 0;
    }
    ++n;
    if (f.depth[static_cast<std::size_t>(i)] > current_.ctx->th_depth && n > 100) break;
  }
  if (config_.inertial) {
    kf->nav = current_.nav;
    kf->has_nav = imu_initialized_ && current_.has_nav;
    KeyFrame* const loaded_end = loaded_chain_end_ && !loaded_chain_end_->bad ? loaded_chain_end_ : nullptr;
    KeyFrame* const previous = last_keyframe_ ? last_keyframe_ : loaded_end;
    kf->previous = previous;
    if (previous) previous->next = kf;
    if (since_keyframe_ && !chain_broken_) kf->imu_from_previous = std::make_shared<ImuPreintegration>(*since_keyframe_);
    since_keyframe_.reset();
    chain_broken_ = false;
  }
  if (relocalizer_) relocalizer_->add(*kf);
  last_keyframe_ = kf;
  loaded_chain_end_ = nullptr;
  last_keyframe_frame_id_ = current_.id;
  return kf;
}

}  // namespace orbgpu::slam
