#include "orbgpu/slam/slam_system.hpp"

#include <chrono>
#include <ctime>
#include <stdexcept>
#include <string>
#include <utility>

#include "inertial_mapping.hpp"
#include "lost_frame_describer.hpp"
#include "orbgpu/slam/imu_preintegration.hpp"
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

SlamSystem::SlamSystem(FrameContext context, SlamConfig config, std::unique_ptr<vpr::GlobalDescriptor> place_descriptor,
                       std::unique_ptr<vpr::GlobalDescriptor> relocalization_descriptor)
    : context_(std::make_shared<const FrameContext>(std::move(context))), config_(config), tracker_(map_, config),
      mapper_(map_, !config.sequential) {
  const bool describes_lost_frames = relocalization_descriptor != nullptr;
  context_->camera.validate();
  if (context_->vocabulary) {
    if (!(config_.relocalization_timeout_s >= 0))
      throw std::invalid_argument("relocalization_timeout_s must be >= 0, not " + std::to_string(config_.relocalization_timeout_s));
    relocalizer_ = std::make_unique<Relocalizer>(map_, context_->vocabulary);
    tracker_.set_relocalizer(relocalizer_.get());
  }
  if (config_.inertial) {
    if (!context_->has_imu) throw std::invalid_argument("stereo-inertial mode needs the IMU's calibration (FrameContext::imu)");
    context_->imu.noise.validate();
    inertial_ = std::make_unique<detail::InertialMapping>(map_, tracker_, mapper_, config_);
    mapper_.set_inertial_chain(config_.inertial_keyframe_period_s);
  }
  if (place_descriptor && !(relocalizer_ && config_.loop_closing))
    throw std::invalid_argument("CNN place recognition needs a vocabulary (its candidates are verified by bag of words) "
                                "and loop closing");
  if (config_.place_exclude_recent < 0)
    throw std::invalid_argument("place_exclude_recent must be >= 0, not " + std::to_string(config_.place_exclude_recent));
  if (relocalizer_ && config_.loop_closing) {
    LoopClosingParams params;
    params.retriever.exclude_recent = static_cast<std::size_t>(config_.place_exclude_recent);
    loop_closer_ = std::make_unique<LoopCloser>(map_, mapper_, tracker_, *relocalizer_, !config_.sequential,
                                                config_.inertial, params, std::move(place_descriptor),
                                                std::move(relocalization_descriptor));
    if (loop_closer_->uses_images())
      relocalizer_->set_global_candidates(
          [closer = loop_closer_.get()](const Frame& frame) { return closer->relocalization_candidates(frame); });
    if (loop_closer_->uses_images() && describes_lost_frames && !config_.sequential)
      lost_frame_describer_ = std::make_unique<detail::LostFrameDescriber>(
          [closer = loop_closer_.get()](const cv::Mat& image) { return closer->describe_lost_frame(image); });
  }
  if (inertial_ || loop_closer_)
    mapper_.set_keyframe_hook([this](KeyFrame* kf) {
      if (inertial_) inertial_->on_keyframe(kf);
      if (loop_closer_) loop_closer_->insert(kf);
    });
}

// The mapper's thread (and with it the hook) ends before inertial_ goes.
SlamSystem::~SlamSystem() {
  flush();
  mapper_.set_keyframe_hook(nullptr);
}

LoopClosingStats SlamSystem::loop_closing_stats() const {
  return loop_closer_ ? loop_closer_->stats() : LoopClosingStats{};
}

std::vector<InertialEvent> SlamSystem::inertial_events() const {
  return inertial_ ? inertial_->events() : std::vector<InertialEvent>{};
}

std::shared_ptr<const ImuPreintegration> SlamSystem::preintegrate(std::int64_t t0, std::int64_t t1, std::string& note) const {
  if (imu_.empty()) {
    note = "no IMU sample up to this frame";
    return nullptr;
  }
  ImuMeasurements window = imu_;
  // Held at the ends where the stream does not reach them; the interval's report then shows the
  // longer step as a gap.
  if (window.front().timestamp_ns > t0) {
    ImuMeasurement held = window.front();
    held.timestamp_ns = t0;
    window.insert(window.begin(), held);
  }
  if (window.back().timestamp_ns < t1) {
    ImuMeasurement held = window.back();
    held.timestamp_ns = t1;
    window.push_back(held);
  }
  try {
    auto p = std::make_shared<const ImuPreintegration>(
        ImuPreintegration::from_samples(window, t0, t1, tracker_.bias_estimate(), context_->imu.noise));
    const ImuIntervalReport& r = p->report();
    if (r.degraded())
      note = "IMU interval degraded: " + std::to_string(r.samples_inside) + " samples inside, longest step " +
             std::to_string(r.largest_gap_s) + " s (limit " + std::to_string(r.gap_limit_s) + " s)";
    return p;
  } catch (const std::invalid_argument& e) {
    note = e.what();
    return nullptr;
  }
}

void SlamSystem::flush() {
  mapper_.flush();
  if (loop_closer_) {
    loop_closer_->flush();
    mapper_.flush();
  }
}

MapFileSummary SlamSystem::load_map(const std::filesystem::path& file, bool localize) {
  if (next_frame_id_ > 0) throw std::logic_error("a map is loaded before the first frame");
  if (!relocalizer_) throw std::invalid_argument("loading a map needs a vocabulary (FrameContext::vocabulary) to relocalize in it");
  std::lock_guard<std::mutex> lock(map_.mutex());
  const MapFileSummary loaded = slam::load_map(file, context_, map_);
  for (KeyFrame* kf : map_.keyframes()) relocalizer_->add(*kf);
  // A map without an initialized IMU (a stereo map, a version-1 file) starts the inertial
  // initialization anew, as ORB-SLAM3 does for a map that is not IMU-initialized.
  if (inertial_ && loaded.inertial && loaded.inertial->imu_initialized) {
    tracker_.restore_imu_initialization(loaded.inertial->bias);
    inertial_->restore(loaded.inertial->initialized_at_ns, loaded.inertial->refinements);
  }
  loaded_keyframes_ = map_.all_keyframes().size();
  mapper_.set_loaded_keyframes(loaded_keyframes_);
  tracker_.start_in_loaded_map(localize);
  return loaded;
}

std::size_t SlamSystem::active_keyframes() {
  flush();
  std::lock_guard<std::mutex> lock(map_.mutex());
  return map_.keyframe_count();
}

std::size_t SlamSystem::active_points() {
  flush();
  std::lock_guard<std::mutex> lock(map_.mutex());
  return map_.point_count();
}

MapFileSummary SlamSystem::save_map(const std::filesystem::path& file) {
  flush();
  std::lock_guard<std::mutex> lock(map_.mutex());
  std::optional<InertialMapState> state;
  if (inertial_ && tracker_.imu_initialized())
    state = InertialMapState{true, inertial_->refinements(), inertial_->initialized_at_ns(), tracker_.bias_estimate()};
  else if (inertial_)
    state = InertialMapState{};
  return slam::save_map(map_, *context_, file, state);
}

FrameReport SlamSystem::process(std::int64_t timestamp_ns, StereoFeatures features, const ImuMeasurements& imu,
                                const cv::Mat& left_image) {
  // Before anything changes: an error of the describer's thread leaves this frame to a new call.
  if (lost_frame_describer_)
    if (auto ready = lost_frame_describer_->take()) lost_descriptor_ = std::move(*ready);
  if (!left_image.empty() && left_image.type() != CV_8UC1)
    throw std::invalid_argument("the left image must be CV_8UC1 (8-bit gray)");
  if (next_frame_id_ > 0 && timestamp_ns <= last_timestamp_ns_)
    throw std::invalid_argument("frame timestamps must increase: " + std::to_string(timestamp_ns) + " after " +
                                std::to_string(last_timestamp_ns_));
  for (const ImuMeasurement& m : imu) {
    if (!imu_.empty() && m.timestamp_ns <= imu_.back().timestamp_ns)
      throw std::invalid_argument("IMU timestamps must increase: " + std::to_string(m.timestamp_ns) + " after " +
                                  std::to_string(imu_.back().timestamp_ns));
    if (m.timestamp_ns > timestamp_ns)
      throw std::invalid_argument("an IMU sample at " + std::to_string(m.timestamp_ns) + " is later than its frame at " +
                                  std::to_string(timestamp_ns));
    imu_.push_back(m);
  }
  const std::int64_t previous_ns = last_timestamp_ns_;
  last_timestamp_ns_ = timestamp_ns;
  FrameReport report;
  report.frame = next_frame_id_;
  report.timestamp_ns = timestamp_ns;
  auto frame_features = FrameFeatures::from_stereo(std::move(features), context_->camera);
  for (const float d : frame_features->depth) report.stereo_points += d > 0 ? 1 : 0;
  Frame frame(next_frame_id_++, timestamp_ns, context_, std::move(frame_features));

  const bool idle = mapper_.idle();
  const int queued = mapper_.queued();
  const auto t0 = std::chrono::steady_clock::now();
  const double cpu0 = thread_cpu_ms();
  // A lost frame's CNN descriptor outside the map's lock: under it, local mapping and loop
  // closing would wait for the network (hundreds of milliseconds on a CPU). Sequential, it is
  // computed here for this frame; threaded, this frame gets the newest one finished (of an
  // earlier lost frame), so that tracking does not wait for it either. Only this thread changes
  // the tracker's state; a frame without features is not relocalized.
  const TrackingState state = tracker_.state();
  const bool has_features = frame.size() > 0;
  if (loop_closer_ && has_features && (state == TrackingState::Lost || state == TrackingState::Relocalizing)) {
    if (lost_frame_describer_) frame.place_descriptor = std::exchange(lost_descriptor_, {});
    else frame.place_descriptor = loop_closer_->describe_lost_frame(left_image);
  }
  TrackResult result;
  {
    std::lock_guard<std::mutex> lock(map_.mutex());
    if (inertial_ && frame.id > 0) frame.imu_from_last_frame = preintegrate(previous_ns, timestamp_ns, report.imu_note);
    result = tracker_.track(std::move(frame), idle, queued);
    const Frame& tracked = tracker_.last_frame();
    const bool has_pose = result.state == TrackingState::Ok || result.state == TrackingState::RecentlyLost;
    if (has_pose && tracked.reference)
      records_.push_back({timestamp_ns, tracked.reference, tracked.T_cw * tracked.reference->T_cw.inverse()});
    report.imu_initialized = tracker_.imu_initialized();
    report.has_nav = tracked.has_nav && report.imu_initialized;
    report.nav = tracked.nav;
    if (result.new_keyframe && loop_closer_ && loop_closer_->uses_images())
      result.new_keyframe->place_image = left_image.clone();  // the caller may reuse its buffer
    // Threaded, queued under the map's lock: a loop correction, which takes it next, finds the
    // keyframe in the queue (LocalMapper::connect_queued) rather than nowhere.
    if (result.new_keyframe && !config_.sequential) mapper_.insert(result.new_keyframe);
  }
  if (lost_frame_describer_) {
    // Threaded: a frame still lost after this try (BoW's candidates, or those of an earlier
    // descriptor) is described on the describer's thread, for a later frame's relocalization.
    if (result.state != TrackingState::Lost && result.state != TrackingState::Relocalizing)
      forget_lost_descriptors();
    else if (has_features && !left_image.empty())
      lost_frame_describer_->submit(left_image.clone());  // the caller may reuse its buffer
  }
  report.tracking_ms = ms_since(t0);
  report.tracking_cpu_ms = thread_cpu_ms() - cpu0;
  report.state = result.state;
  report.tracked_points = result.inliers;
  report.keyframe = result.new_keyframe != nullptr;
  report.new_map = result.initialized;
  report.relocalized = result.relocalized;

  if (result.new_keyframe) {
    const auto t1 = std::chrono::steady_clock::now();
    if (config_.sequential) {
      mapper_.insert(result.new_keyframe);
      report.local_mapping_ms = ms_since(t1);
    }
    if (loop_closer_) {
      const auto t2 = std::chrono::steady_clock::now();
      loop_closer_->run_queued();
      if (config_.sequential) report.loop_closing_ms = ms_since(t2);
    }
  }
  if (result.reset_map) {
    flush();
    std::lock_guard<std::mutex> lock(map_.mutex());
    tracker_.reset();
    mapper_.reset();
    if (inertial_) inertial_->reset();
    if (loop_closer_) loop_closer_->reset();
    if (lost_frame_describer_) forget_lost_descriptors();
  }
  // Only the last sample is needed again: it starts the next interval's interpolation.
  if (imu_.size() > 1) imu_.erase(imu_.begin(), imu_.end() - 1);
  {
    std::lock_guard<std::mutex> lock(map_.mutex());
    report.map_keyframes = static_cast<int>(map_.keyframe_count());
    report.map_points = static_cast<int>(map_.point_count());
  }
  return report;
}

void SlamSystem::forget_lost_descriptors() {
  lost_frame_describer_->cancel();
  lost_descriptor_.clear();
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
    if (!kf->bad && kf->id >= loaded_keyframes_) out.push_back({kf->timestamp_ns, kf->T_cw.inverse()});
  return out;
}

}  // namespace orbgpu::slam
