#include "orbgpu/slam/local_mapper.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "inertial_ba_terms.hpp"
#include "orbgpu/slam/local_bundle_adjustment.hpp"
#include "orbgpu/slam/orb_matcher.hpp"
#include "orbgpu/slam/pose_optimizer.hpp"
#include "orbgpu/slam/triangulation.hpp"

namespace orbgpu::slam {

namespace {
double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

LocalMapper::LocalMapper(Map& map, bool threaded) : map_(map), threaded_(threaded) {
  if (threaded_) thread_ = std::thread([this] { run(); });
}

LocalMapper::~LocalMapper() {
  if (!thread_.joinable()) return;
  {
    std::lock_guard<std::mutex> lock(queue_mutex_);
    finish_ = true;
    stop_requested_ = false;
  }
  queue_cv_.notify_all();
  thread_.join();
}

void LocalMapper::insert(KeyFrame* kf) {
  if (!threaded_) {
    process(kf, false);
    return;
  }
  {
    std::lock_guard<std::mutex> lock(queue_mutex_);
    queue_.push_back(kf);
  }
  queue_cv_.notify_all();
}

int LocalMapper::queued() const {
  std::lock_guard<std::mutex> lock(queue_mutex_);
  return static_cast<int>(queue_.size());
}

bool LocalMapper::idle() const {
  std::lock_guard<std::mutex> lock(queue_mutex_);
  return queue_.empty() && !busy_;
}

void LocalMapper::flush() {
  if (!threaded_) return;
  std::unique_lock<std::mutex> lock(queue_mutex_);
  state_cv_.wait(lock, [this] { return (queue_.empty() || stopped_) && !busy_; });
}

void LocalMapper::request_stop() {
  std::lock_guard<std::mutex> lock(queue_mutex_);
  stop_requested_ = true;
  interrupt_ba_ = true;
  queue_cv_.notify_all();
}

void LocalMapper::wait_until_stopped() {
  if (!threaded_) return;
  std::unique_lock<std::mutex> lock(queue_mutex_);
  state_cv_.wait(lock, [this] { return !stop_requested_ || stopped_ || (!busy_ && queue_.empty()); });
}

void LocalMapper::release() {
  {
    std::lock_guard<std::mutex> lock(queue_mutex_);
    stop_requested_ = false;
    stopped_ = false;
  }
  queue_cv_.notify_all();
}

void LocalMapper::reset() {
  std::lock_guard<std::mutex> lock(queue_mutex_);
  queue_.clear();
  recent_.clear();
  connected_early_.clear();
}

void LocalMapper::connect_queued() {
  std::vector<KeyFrame*> queued;
  {
    std::lock_guard<std::mutex> lock(queue_mutex_);
    queued.assign(queue_.begin(), queue_.end());
  }
  for (KeyFrame* kf : queued)
    if (!kf->bad && connected_early_.count(kf) == 0) connected_early_.emplace(kf, connect(kf));
}

LocalMappingStats LocalMapper::last_stats() const {
  std::lock_guard<std::mutex> lock(queue_mutex_);
  return stats_;
}

LocalMappingTimes LocalMapper::times() const {
  std::lock_guard<std::mutex> lock(queue_mutex_);
  return times_;
}

void LocalMapper::run() {
  for (;;) {
    KeyFrame* kf = nullptr;
    bool more = false;
    {
      std::unique_lock<std::mutex> lock(queue_mutex_);
      for (;;) {
        if (stop_requested_) {
          stopped_ = true;
          state_cv_.notify_all();
        } else if (finish_ || !queue_.empty()) {
          break;
        }
        queue_cv_.wait(lock);
        if (finish_ && !stop_requested_) break;
      }
      stopped_ = false;
      if (queue_.empty()) return;
      kf = queue_.front();
      queue_.pop_front();
      more = !queue_.empty();
      busy_ = true;
    }
    process(kf, more);
    {
      std::lock_guard<std::mutex> lock(queue_mutex_);
      busy_ = false;
    }
    state_cv_.notify_all();
  }
}

void LocalMapper::process(KeyFrame* kf, bool more_queued) {
  const auto t0 = std::chrono::steady_clock::now();
  LocalMappingStats stats;
  std::unique_ptr<LocalBundleAdjustment> ba;
  std::uint64_t epoch = 0;
  {
    std::lock_guard<std::mutex> lock(map_.mutex());
    current_ = kf;
    work_ = {};
    const auto early = connected_early_.find(kf);
    std::vector<MapPoint*> fresh;
    if (early != connected_early_.end()) {
      fresh = std::move(early->second);
      connected_early_.erase(early);
    } else if (!kf->bad) {
      fresh = connect(kf);
    }
    if (!kf->bad) {
      recent_.insert(recent_.end(), fresh.begin(), fresh.end());
      cull_recent_points();
      create_new_points();
      if (!more_queued) search_in_neighbours();
    }
    // Skipped when more keyframes wait (as ORB-SLAM) and while the map is too small.
    if (!more_queued && !kf->bad && map_.keyframe_count() > 2) {
      ba = std::make_unique<LocalBundleAdjustment>(kf, inertial_ba_ ? inertial_window_ : 0);
      if (inertial_ba_) ba->add_terms(std::make_unique<detail::InertialBaTerms>(ba->keyframes(), ba->optimized_keyframes(), kf->ctx->imu.T_bc, true));
    }
    epoch = map_.epoch();
    interrupt_ba_ = false;
  }
  if (ba) work_.ba_interrupted = !ba->solve(threaded_ ? &interrupt_ba_ : nullptr);  // unlocked: tracking goes on
  {
    std::lock_guard<std::mutex> lock(map_.mutex());
    if (ba && map_.epoch() == epoch) {
      work_.ba_outliers = ba->apply(kf->ctx->scales);
    } else if (ba) {
      work_.ba_stale = true;  // the map moved meanwhile: these poses are no longer the map's
    }
    if (!kf->bad) cull_keyframes();
    map_.purge_bad();
    if (hook_) hook_(kf);
    stats = work_;
  }
  const double ms = ms_since(t0);
  std::lock_guard<std::mutex> lock(queue_mutex_);
  stats_ = stats;
  ++times_.keyframes;
  times_.total_ms += ms;
  times_.max_ms = std::max(times_.max_ms, ms);
}

std::vector<MapPoint*> LocalMapper::connect(KeyFrame* kf) {
  std::vector<MapPoint*> fresh;
  const ScaleTables& scales = kf->ctx->scales;
  for (int i = 0; i < kf->size(); ++i) {
    MapPoint* p = kf->points[static_cast<std::size_t>(i)];
    if (!p) continue;
    if (p->bad) {
      kf->erase_point(i);
      continue;
    }
    if (!p->is_in(kf)) {
      p->add_observation(kf, i);
      p->update_normal_and_depth(scales);
      p->compute_distinctive_descriptor();
    } else {
      fresh.push_back(p);  // created by tracking with this keyframe
    }
  }
  kf->update_connections();
  map_.add(kf);
  return fresh;
}

void LocalMapper::cull_recent_points() {
  constexpr int kThObs = 3;
  const std::uint64_t current = current_->id;
  for (auto it = recent_.begin(); it != recent_.end();) {
    MapPoint* p = *it;
    if (p->bad) {
      it = recent_.erase(it);
    } else if (p->found_ratio() < 0.25) {
      p->set_bad();
      ++work_.culled_points;
      it = recent_.erase(it);
    } else if (current >= p->first_kf_id + 2 && p->observation_count() <= kThObs) {
      p->set_bad();
      ++work_.culled_points;
      it = recent_.erase(it);
    } else if (current >= p->first_kf_id + 3) {
      it = recent_.erase(it);
    } else {
      ++it;
    }
  }
}

void LocalMapper::create_new_points() {
  KeyFrame* kf1 = current_;
  const FrameContext& ctx = *kf1->ctx;
  const StereoCamera& cam = ctx.camera;
  const ScaleTables& scales = ctx.scales;
  const double ratio_factor = 1.5 * scales.scale_factors.at(1);
  const Eigen::Vector3d O1 = kf1->T_cw.centre();
  const auto normalized = [&](const cv::KeyPoint& k) {
    return Eigen::Vector2d((k.pt.x - cam.cx) / cam.fx, (k.pt.y - cam.cy) / cam.fy);
  };
  const auto unproject = [&](const KeyFrame& kf, int i) {
    const cv::KeyPoint& k = kf.features->keys[static_cast<std::size_t>(i)];
    const Eigen::Vector3d pc = cam.unproject(k.pt.x, k.pt.y, kf.features->depth[static_cast<std::size_t>(i)]);
    return Eigen::Vector3d(kf.T_cw.R.transpose() * (pc - kf.T_cw.t));
  };
  // Reprojection error test of x in keyframe kf at keypoint i.
  const auto reprojects = [&](const KeyFrame& kf, int i, const Eigen::Vector3d& x) {
    const Eigen::Vector3d pc = kf.T_cw * x;
    if (pc.z() <= 0) return false;
    const cv::KeyPoint& k = kf.features->keys[static_cast<std::size_t>(i)];
    const double s2 = scales.sigma2[static_cast<std::size_t>(k.octave)];
    const Eigen::Vector2d uv = cam.project(pc);
    const double ex = uv.x() - k.pt.x, ey = uv.y() - k.pt.y;
    const float ur = kf.features->u_right[static_cast<std::size_t>(i)];
    if (ur < 0) return ex * ex + ey * ey <= kChi2Mono * s2;
    const double er = uv.x() - cam.bf / pc.z() - ur;
    return ex * ex + ey * ey + er * er <= kChi2Stereo * s2;
  };

  for (KeyFrame* kf2 : kf1->best_covisibles(10)) {
    if (kf2->bad) continue;
    const Eigen::Vector3d O2 = kf2->T_cw.centre();
    if ((O2 - O1).norm() < cam.baseline()) continue;
    const auto matches = search_for_triangulation(*kf1, *kf2, fundamental_matrix(*kf1, *kf2));
    for (const auto& [i1, i2] : matches) {
      const cv::KeyPoint& k1 = kf1->features->keys[static_cast<std::size_t>(i1)];
      const cv::KeyPoint& k2 = kf2->features->keys[static_cast<std::size_t>(i2)];
      const float d1 = kf1->features->depth[static_cast<std::size_t>(i1)];
      const float d2 = kf2->features->depth[static_cast<std::size_t>(i2)];
      const bool stereo1 = kf1->features->u_right[static_cast<std::size_t>(i1)] >= 0;
      const bool stereo2 = kf2->features->u_right[static_cast<std::size_t>(i2)] >= 0;
      const Eigen::Vector2d xn1 = normalized(k1), xn2 = normalized(k2);
      const Eigen::Vector3d ray1 = kf1->T_cw.R.transpose() * Eigen::Vector3d(xn1.x(), xn1.y(), 1.0);
      const Eigen::Vector3d ray2 = kf2->T_cw.R.transpose() * Eigen::Vector3d(xn2.x(), xn2.y(), 1.0);
      const double cos_rays = ray1.dot(ray2) / (ray1.norm() * ray2.norm());
      double cos_stereo1 = cos_rays + 1, cos_stereo2 = cos_rays + 1;
      if (stereo1) cos_stereo1 = std::cos(2 * std::atan2(cam.baseline() / 2, static_cast<double>(d1)));
      if (stereo2) cos_stereo2 = std::cos(2 * std::atan2(cam.baseline() / 2, static_cast<double>(d2)));
      const double cos_stereo = std::min(cos_stereo1, cos_stereo2);
      Eigen::Vector3d x;
      if (cos_rays < cos_stereo && cos_rays > 0 && (stereo1 || stereo2 || cos_rays < 0.9998)) {
        const auto t = triangulate(xn1, xn2, kf1->T_cw, kf2->T_cw);
        if (!t) continue;
        x = *t;
      } else if (stereo1 && cos_stereo1 < cos_stereo2) {
        x = unproject(*kf1, i1);
      } else if (stereo2 && cos_stereo2 < cos_stereo1) {
        x = unproject(*kf2, i2);
      } else {
        continue;
      }
      if (!x.allFinite() || !reprojects(*kf1, i1, x) || !reprojects(*kf2, i2, x)) continue;
      const double dist1 = (x - O1).norm(), dist2 = (x - O2).norm();
      if (dist1 == 0 || dist2 == 0) continue;
      const double ratio_dist = dist2 / dist1;
      const double ratio_octave = static_cast<double>(scales.scale_factors[static_cast<std::size_t>(k1.octave)]) /
                                  scales.scale_factors[static_cast<std::size_t>(k2.octave)];
      if (ratio_dist * ratio_factor < ratio_octave || ratio_dist > ratio_octave * ratio_factor) continue;
      MapPoint* p = map_.create_point(x, kf1, cv::Mat(1, 32, CV_8U, const_cast<unsigned char*>(kf1->features->descriptor(i1))));
      p->add_observation(kf1, i1);
      p->add_observation(kf2, i2);
      kf1->add_point(p, i1);
      kf2->add_point(p, i2);
      p->compute_distinctive_descriptor();
      p->update_normal_and_depth(scales);
      map_.add(p);
      recent_.push_back(p);
      ++work_.new_points;
    }
  }
}

void LocalMapper::search_in_neighbours() {
  KeyFrame* kf = current_;
  const std::uint64_t mark = kf->id;
  std::vector<KeyFrame*> targets;
  for (KeyFrame* k : kf->best_covisibles(10)) {
    if (k->bad || k->fuse_target_kf == mark) continue;
    k->fuse_target_kf = mark;
    targets.push_back(k);
  }
  const std::size_t first_ring = targets.size();
  for (std::size_t t = 0; t < first_ring; ++t)
    for (KeyFrame* k2 : targets[t]->best_covisibles(5)) {
      if (k2->bad || k2->fuse_target_kf == mark || k2 == kf) continue;
      k2->fuse_target_kf = mark;
      targets.push_back(k2);
    }
  for (KeyFrame* k : targets) work_.fused += fuse(*k, kf->points, 3.0);
  std::vector<MapPoint*> candidates;
  for (KeyFrame* k : targets)
    for (MapPoint* p : k->points)
      if (p && !p->bad && p->fuse_candidate_kf != mark) {
        p->fuse_candidate_kf = mark;
        candidates.push_back(p);
      }
  work_.fused += fuse(*kf, candidates, 3.0);
  for (MapPoint* p : kf->points)
    if (p && !p->bad) {
      p->compute_distinctive_descriptor();
      p->update_normal_and_depth(kf->ctx->scales);
    }
  kf->update_connections();
}

void LocalMapper::cull_keyframes() {
  constexpr int kThObs = 3;
  const double th_depth = current_->ctx->th_depth;
  for (KeyFrame* kf : current_->covisibles()) {
    if (kf->is_root || kf->bad) continue;
    if (chain_max_gap_s_ > 0) {
      if (!kf->previous || !kf->next) continue;
      // Two recordings: their clocks do not compare, and in real time they lie far apart.
      if ((kf->previous->id < loaded_keyframes_) != (kf->next->id < loaded_keyframes_)) continue;
      if (static_cast<double>(kf->next->timestamp_ns - kf->previous->timestamp_ns) * 1e-9 > chain_max_gap_s_) continue;
    }
    int n_points = 0, n_redundant = 0;
    for (int i = 0; i < kf->size(); ++i) {
      MapPoint* p = kf->points[static_cast<std::size_t>(i)];
      if (!p || p->bad) continue;
      const float d = kf->features->depth[static_cast<std::size_t>(i)];
      if (d > th_depth || d < 0) continue;
      ++n_points;
      if (p->observation_count() <= kThObs) continue;
      const int level = kf->features->keys[static_cast<std::size_t>(i)].octave;
      int n_obs = 0;
      for (const auto& [other, index] : p->observations()) {
        if (other == kf) continue;
        if (other->features->keys[static_cast<std::size_t>(index)].octave <= level + 1 && ++n_obs >= kThObs) break;
      }
      if (n_obs >= kThObs) ++n_redundant;
    }
    if (n_points > 0 && n_redundant > 0.9 * n_points) {
      kf->set_bad();
      if (kf->bad) ++work_.culled_keyframes;
    }
  }
}

}  // namespace orbgpu::slam
