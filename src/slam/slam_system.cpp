#include "orbgpu/slam/slam_system.hpp"

#include <chrono>
#include <ctime>

#include "orbgpu/slam/local_bundle_adjustment.hpp"

namespace orbgpu::slam {

namespace {
double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}
double thread_cpu_ms() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) * 1e-6;
}
}  // namespace

SlamSystem::SlamSystem(FrameContext context, SlamConfig config)
    : context_(std::make_shared<const FrameContext>(std::move(context))), config_(config), tracker_(map_, config),
      mapper_(map_) {
  context_->camera.validate();
  if (!config_.sequential) thread_ = std::thread([this] { worker(); });
}

SlamSystem::~SlamSystem() {
  if (thread_.joinable()) {
    {
      std::lock_guard<std::mutex> lock(queue_mutex_);
      stop_ = true;
    }
    queue_cv_.notify_all();
    thread_.join();
  }
}

void SlamSystem::worker() {
  for (;;) {
    KeyFrame* kf = nullptr;
    bool more = false;
    {
      std::unique_lock<std::mutex> lock(queue_mutex_);
      queue_cv_.wait(lock, [this] { return stop_ || !queue_.empty(); });
      if (queue_.empty()) return;
      kf = queue_.front();
      queue_.pop_front();
      more = !queue_.empty();
      busy_ = true;
    }
    std::unique_ptr<LocalBundleAdjustment> ba;
    {
      std::lock_guard<std::mutex> lock(map_.mutex());
      mapper_.begin(kf, more);
      ba = mapper_.gather_ba(more);
    }
    if (ba) ba->solve();  // the map stays unlocked: tracking goes on meanwhile
    {
      std::lock_guard<std::mutex> lock(map_.mutex());
      mapper_.finish(std::move(ba));
    }
    {
      std::lock_guard<std::mutex> lock(queue_mutex_);
      busy_ = false;
    }
    idle_cv_.notify_all();
  }
}

void SlamSystem::flush() {
  if (config_.sequential) return;
  std::unique_lock<std::mutex> lock(queue_mutex_);
  idle_cv_.wait(lock, [this] { return queue_.empty() && !busy_; });
}

FrameReport SlamSystem::process(std::int64_t timestamp_ns, StereoFeatures features) {
  FrameReport report;
  report.frame = next_frame_id_;
  report.timestamp_ns = timestamp_ns;
  auto frame_features = FrameFeatures::from_stereo(std::move(features), context_->camera);
  for (const float d : frame_features->depth) report.stereo_points += d > 0 ? 1 : 0;
  Frame frame(next_frame_id_++, timestamp_ns, context_, std::move(frame_features));

  bool idle = true;
  int queued = 0;
  if (!config_.sequential) {
    std::lock_guard<std::mutex> lock(queue_mutex_);
    idle = queue_.empty() && !busy_;
    queued = static_cast<int>(queue_.size());
  }
  const auto t0 = std::chrono::steady_clock::now();
  const double cpu0 = thread_cpu_ms();
  TrackResult result;
  {
    std::lock_guard<std::mutex> lock(map_.mutex());
    result = tracker_.track(std::move(frame), idle, queued);
    const Frame& tracked = tracker_.last_frame();
    if (result.state == TrackingState::Ok && tracked.reference)
      records_.push_back({timestamp_ns, tracked.reference, tracked.T_cw * tracked.reference->T_cw.inverse()});
  }
  report.tracking_ms = ms_since(t0);
  report.tracking_cpu_ms = thread_cpu_ms() - cpu0;
  report.state = result.state;
  report.tracked_points = result.inliers;
  report.keyframe = result.new_keyframe != nullptr;
  report.new_map = result.initialized;

  if (result.new_keyframe) {
    if (config_.sequential) {
      const auto t1 = std::chrono::steady_clock::now();
      mapper_.process(result.new_keyframe);
      report.local_mapping_ms = ms_since(t1);
    } else {
      {
        std::lock_guard<std::mutex> lock(queue_mutex_);
        queue_.push_back(result.new_keyframe);
      }
      queue_cv_.notify_one();
    }
  }
  if (result.state == TrackingState::Lost) {
    flush();
    std::lock_guard<std::mutex> lock(map_.mutex());
    tracker_.reset();
    mapper_.reset();
  }
  {
    std::lock_guard<std::mutex> lock(map_.mutex());
    report.map_keyframes = static_cast<int>(map_.keyframe_count());
    report.map_points = static_cast<int>(map_.point_count());
  }
  return report;
}

std::vector<PoseStamped> SlamSystem::camera_trajectory() {
  flush();
  std::lock_guard<std::mutex> lock(map_.mutex());
  std::vector<PoseStamped> out;
  out.reserve(records_.size());
  for (const Record& r : records_) {
    // A culled reference is replaced by its parent chain.
    Rigid3 T_cr = r.T_cr;
    const KeyFrame* kf = r.reference;
    for (int guard = 0; kf->bad && kf->parent && guard < 100000; ++guard) {
      T_cr = T_cr * kf->T_cp;
      kf = kf->parent;
    }
    out.push_back({r.timestamp_ns, (T_cr * kf->T_cw).inverse()});
  }
  return out;
}

std::vector<PoseStamped> SlamSystem::keyframe_trajectory() {
  flush();
  std::lock_guard<std::mutex> lock(map_.mutex());
  std::vector<PoseStamped> out;
  for (const auto& kf : map_.all_keyframes())
    if (!kf->bad) out.push_back({kf->timestamp_ns, kf->T_cw.inverse()});
  return out;
}

}  // namespace orbgpu::slam
