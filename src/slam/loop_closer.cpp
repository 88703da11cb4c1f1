#include "orbgpu/slam/loop_closer.hpp"

#include <chrono>
#include <cmath>
#include <utility>

#include "essential_graph.hpp"
#include "global_bundle_adjustment.hpp"
#include "loop_closer_seams.hpp"
#include "loop_correction.hpp"
#include "loop_snapshot.hpp"
#include "loop_verification.hpp"
#include "map_covisibility.hpp"
#include "orbgpu/slam/map_point.hpp"
#include "orbgpu/slam/tracker.hpp"

namespace orbgpu::slam {

namespace {
double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

LoopCloser::LoopCloser(Map& map, LocalMapper& mapper, Tracker& tracker, const Relocalizer& relocalizer, bool threaded,
                       bool inertial, LoopClosingParams params, std::unique_ptr<vpr::GlobalDescriptor> descriptor,
                       std::unique_ptr<vpr::GlobalDescriptor> frame_descriptor)
    : map_(map), mapper_(mapper), tracker_(tracker), relocalizer_(relocalizer), threaded_(threaded),
      inertial_(inertial), params_(params), descriptor_(std::move(descriptor)),
      frame_descriptor_(descriptor_ ? std::move(frame_descriptor) : nullptr) {
  if (descriptor_) {
    retriever_ = std::make_unique<place::GlobalRetriever>(static_cast<std::size_t>(descriptor_->dimension()),
                                                          params_.retriever);
    stats_.retriever.enabled = true;
    stats_.retriever.model = descriptor_->name();
    stats_.retriever.dimension = descriptor_->dimension();
    stats_.retriever.exclude_recent = params_.retriever.exclude_recent;
    stats_.retriever.top_k = params_.retriever.top_k;
  }
  if (threaded_) thread_ = std::thread([this] { run(); });
}

LoopCloser::~LoopCloser() {
  if (thread_.joinable()) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      finish_ = true;
    }
    cv_.notify_all();
    thread_.join();
  }
  stop_global_ba();
}

void LoopCloser::insert(KeyFrame* kf) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    queue_.push_back(kf);
  }
  cv_.notify_all();
}

void LoopCloser::run_queued() {
  if (threaded_) return;
  for (;;) {
    KeyFrame* kf = nullptr;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (queue_.empty()) return;
      kf = queue_.front();
      queue_.pop_front();
    }
    process(kf);
  }
}

void LoopCloser::flush() {
  if (threaded_) {
    std::unique_lock<std::mutex> lock(mutex_);
    cv_.wait(lock, [this] { return queue_.empty() && !busy_; });
  } else {
    run_queued();
  }
  if (ba_thread_.joinable()) ba_thread_.join();
}

void LoopCloser::reset() {
  std::lock_guard<std::mutex> lock(mutex_);
  pending_ = {};  // the reset map's keyframes are gone
  queue_.clear();
  consistency_.reset();
  any_loop_ = false;
  restart_retriever();
}

void LoopCloser::restart_retriever() {
  if (retriever_) retriever_ = std::make_unique<place::GlobalRetriever>(retriever_->dimension(), params_.retriever);
}

LoopClosingStats LoopCloser::stats() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return stats_;
}

void LoopCloser::run() {
  for (;;) {
    KeyFrame* kf = nullptr;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      cv_.wait(lock, [this] { return finish_ || !queue_.empty(); });
      if (queue_.empty()) return;
      kf = queue_.front();
      queue_.pop_front();
      busy_ = true;
    }
    process(kf);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      busy_ = false;
    }
    cv_.notify_all();
  }
}

void LoopCloser::record_descriptor_error(const std::string& what) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (stats_.retriever.descriptor_errors++ == 0) stats_.retriever.first_descriptor_error = what;
}

std::vector<float> LoopCloser::describe(KeyFrame* kf) {
  cv::Mat image;
  {
    std::lock_guard<std::mutex> lock(map_.mutex());
    image = kf->place_image;
    kf->place_image.release();
  }
  if (image.empty()) return {};
  std::vector<float> descriptor;
  try {
    descriptor = descriptor_->describe(image);
  } catch (const std::exception& e) {
    // A failing network (a device error, say) must not end the closer's thread and the process:
    // the keyframe goes without a descriptor, and the failure is reported in the stats.
    record_descriptor_error(e.what());
    return {};
  }
  double norm2 = 0.0;
  for (const float v : descriptor) norm2 += static_cast<double>(v) * v;
  // A zero (or non-finite) network output has no direction to compare.
  if (!std::isfinite(norm2) || std::fabs(std::sqrt(norm2) - 1.0) > 1e-3) return {};
  return descriptor;
}

std::vector<place::KeyframeId> LoopCloser::retriever_candidates(const KeyFrame& kf, std::vector<float> descriptor,
                                                                double descriptor_ms) {
  std::vector<place::KeyframeId> candidates;
  if (descriptor.empty()) {
    std::lock_guard<std::mutex> lock(mutex_);
    ++stats_.retriever.without_descriptor;
    return candidates;
  }
  const place::Retrieval r = retriever_->query_and_add(kf.id, std::move(descriptor));
  for (const place::RetrievalMatch& m : r.survivors) {
    KeyFrame* c = map_.all_keyframes().at(m.id).get();
    if (!c->bad && kf.connections().count(c) == 0) candidates.push_back(m.id);
  }
  RetrieverQuery q;
  q.keyframe = kf.id;
  q.threshold = r.threshold;
  q.best_score = r.scored > 0 ? r.best_score : 0.0;
  q.scored = r.scored;
  q.survivors = r.survivors;
  q.descriptor_ms = descriptor_ms;
  std::lock_guard<std::mutex> lock(mutex_);
  RetrieverStats& s = stats_.retriever;
  ++s.described;
  s.descriptor_ms += descriptor_ms;
  s.survivors += static_cast<int>(r.survivors.size());
  s.candidates += static_cast<int>(candidates.size());
  s.queries.push_back(std::move(q));
  return candidates;
}

std::vector<float> LoopCloser::describe_lost_frame(const cv::Mat& left_image) {
  if (!frame_descriptor_ || left_image.empty()) return {};
  {
    std::lock_guard<std::mutex> map_lock(map_.mutex());  // the closer's thread replaces the retriever under it
    if (!retriever_ || retriever_->size() == 0) return {};
  }
  try {
    return frame_descriptor_->describe(left_image);
  } catch (const std::exception& e) {
    record_descriptor_error(e.what());
    return {};  // BoW's candidates only
  }
}

std::vector<place::KeyframeId> LoopCloser::relocalization_candidates(const Frame& frame) {
  std::vector<place::KeyframeId> out;
  const std::vector<float>& d = frame.place_descriptor;
  if (!retriever_ || d.empty()) return out;
  double norm2 = 0.0;
  for (const float v : d) norm2 += static_cast<double>(v) * v;
  if (std::isfinite(norm2) && std::fabs(std::sqrt(norm2) - 1.0) <= 1e-3)
    for (const place::RetrievalMatch& m : retriever_->rank_all(d))
      if (!map_.all_keyframes().at(m.id)->bad) out.push_back(m.id);
  std::lock_guard<std::mutex> lock(mutex_);
  ++stats_.retriever.relocalization_queries;
  stats_.retriever.relocalization_candidates += static_cast<int>(out.size());
  return out;
}

void LoopCloser::drop_pending() {  // under the map's lock
  if (!pending_.keyframe) return;
  pending_.keyframe->unpin();
  pending_.candidate->unpin();
  pending_ = {};
}

bool LoopCloser::retry_pending() {
  if (!pending_.keyframe) return false;
  {
    std::lock_guard<std::mutex> map_lock(map_.mutex());
    if (pending_.keyframe->bad || pending_.candidate->bad) {
      drop_pending();
      return false;
    }
  }
  ++pending_.retries;
  bool unconfirmed = false;
  const bool closed = verify_and_close(pending_.keyframe, pending_.candidate, pending_.retries, unconfirmed);
  std::lock_guard<std::mutex> map_lock(map_.mutex());
  if (closed || !unconfirmed || pending_.retries >= kMaxRetries) drop_pending();
  return closed;
}

void LoopCloser::process(KeyFrame* kf) {
  // A loop waiting for confirmations first: this keyframe (mapped now) may be one of them.
  if (retry_pending()) return;
  std::vector<float> descriptor;
  double descriptor_ms = 0.0;
  if (descriptor_) {  // before the map's lock: tracking and local mapping go on meanwhile
    const auto t0 = std::chrono::steady_clock::now();
    descriptor = describe(kf);
    descriptor_ms = ms_since(t0);
  }
  std::vector<KeyFrame*> consistent;
  {
    std::lock_guard<std::mutex> map_lock(map_.mutex());
    if (map_.map_count() != map_count_) {  // a new map: the old one's loops are gone
      map_count_ = map_.map_count();
      drop_pending();
      consistency_.reset();
      any_loop_ = false;
      restart_retriever();
    }
    const place::KeyframeDatabase& database = relocalizer_.database();
    if (kf->bad || !database.contains(kf->id)) return;
    // Every keyframe enters the retriever (and its scores the gate), also where no loop is looked
    // for.
    std::vector<place::KeyframeId> retrieved;
    if (retriever_) {
      kf->global_descriptor = descriptor;
      retrieved = retriever_candidates(*kf, std::move(descriptor), descriptor_ms);
    }
    if (static_cast<int>(map_.keyframe_count()) < params_.min_keyframes ||
        (any_loop_ && kf->id < last_loop_kf_ + static_cast<std::uint64_t>(params_.keyframes_between))) {
      consistency_.reset();
      return;
    }
    const detail::MapCovisibility graph(map_);
    std::vector<place::KeyframeId> candidates;
    if (retriever_) {
      candidates = std::move(retrieved);
    } else {
      const double min_score = database.lowest_connected_score(kf->id, kf->bow, graph);
      for (const place::PlaceCandidate& c : database.loop_candidates(kf->id, kf->bow, min_score, graph))
        if (!map_.all_keyframes().at(c.id)->bad) candidates.push_back(c.id);
    }
    // The gate replaces BoW's candidate selection and its temporal consistency check: a survivor
    // goes straight to geometric verification (a revisit's queries need not pass in a row).
    const std::vector<place::KeyframeId> verified = retriever_ ? candidates : consistency_.update(candidates, graph);
    for (const place::KeyframeId id : verified) {
      KeyFrame* candidate = map_.all_keyframes().at(id).get();
      candidate->pin();  // not culled until its verification (and correction) is done
      consistent.push_back(candidate);
    }
    std::lock_guard<std::mutex> lock(mutex_);
    ++stats_.queries;
    stats_.candidates += static_cast<int>(candidates.size());
    stats_.detected += static_cast<int>(consistent.size());
  }
  bool closed = false;
  for (KeyFrame* candidate : consistent) {
    bool unconfirmed = false;
    if (!closed) closed = verify_and_close(kf, candidate, 0, unconfirmed);
    std::lock_guard<std::mutex> map_lock(map_.mutex());
    if (unconfirmed && !closed && !pending_.keyframe) {
      kf->pin();  // the first such candidate waits for the next keyframes, pinned
      pending_ = {kf, candidate, 0};
    } else {
      candidate->unpin();
    }
  }
  if (closed) {  // a loop waiting for this keyframe's confirmation is moot now
    std::lock_guard<std::mutex> map_lock(map_.mutex());
    drop_pending();
  }
}

bool LoopCloser::verify_and_close(KeyFrame* kf, KeyFrame* candidate, int retry, bool& unconfirmed) {
  const auto t0 = std::chrono::steady_clock::now();
  LoopEvent event;
  event.retry = retry;
  for (int attempt = 1;; ++attempt) {
    if (attempt_loop(kf, candidate, event, unconfirmed) == Attempt::Done) break;
    if (attempt == kMaxAttempts) {
      event.accepted = false;
      break;
    }
    std::lock_guard<std::mutex> lock(mutex_);
    ++stats_.verifications_redone;
  }
  event.ms = ms_since(t0);
  std::lock_guard<std::mutex> lock(mutex_);
  stats_.events.push_back(event);
  stats_.accepted += event.accepted ? 1 : 0;
  stats_.retriever.accepted += event.accepted && retriever_ ? 1 : 0;
  return event.accepted;
}

LoopCloser::Attempt LoopCloser::attempt_loop(KeyFrame* kf, KeyFrame* candidate, LoopEvent& event, bool& unconfirmed) {
  std::unique_ptr<detail::LoopSnapshot> snapshot;
  {
    std::lock_guard<std::mutex> map_lock(map_.mutex());
    const auto t0 = std::chrono::steady_clock::now();
    snapshot = std::make_unique<detail::LoopSnapshot>(map_, *kf, *candidate);
    event.snapshot_ms = ms_since(t0);
  }
  detail::LoopMatch match = snapshot->verify();  // unlocked: tracking and local mapping go on
  if (detail::seams::after_loop_verification) detail::seams::after_loop_verification(map_);
  event.frame = kf->frame_id;
  event.keyframe = kf->id;
  event.loop_keyframe = candidate->id;
  event.bow_matches = match.bow_matches;
  event.ransac_inliers = match.ransac_inliers;
  event.inliers = match.inliers;
  event.confirmations = match.confirmations;
  event.accepted = match.accepted;
  unconfirmed = match.lacks_only_confirmation;
  {
    std::lock_guard<std::mutex> map_lock(map_.mutex());
    if (map_.epoch() != snapshot->epoch()) return Attempt::Stale;
    if (match.inliers > 0) event.jump_m = (match.T_cw.centre() - kf->T_cw.centre()).norm();
    if (match.accepted && !detail::plausible_correction(map_, *kf, *candidate, match.T_cw)) {
      event.accepted = false;
      event.implausible = true;
    }
    if (match.inliers > 0) event.tilt_rad = detail::correction_tilt(kf->T_cw, match.T_cw);
    if (match.accepted && inertial_ && tracker_.imu_initialized() && event.tilt_rad > detail::kMaxLoopTiltRad) {
      event.accepted = false;
      event.tilted = true;
    }
  }
  if (!event.accepted) return Attempt::Done;
  return close(kf, candidate, std::move(match.matches), match.T_cw, snapshot->epoch(), event);
}

LoopCloser::Attempt LoopCloser::close(KeyFrame* kf, KeyFrame* loop, std::vector<MapPoint*> matches, const Rigid3& T_cw,
                                      std::uint64_t epoch, LoopEvent& event) {
  stop_global_ba();
  mapper_.request_stop();
  mapper_.wait_until_stopped();
  Attempt outcome = Attempt::Done;
  std::unique_ptr<detail::EssentialGraphSnapshot> graph;
  detail::EssentialGraphInput graph_input;
  Rigid3 told_tracker;  // the current keyframe's pose the tracker last heard of
  {
    std::lock_guard<std::mutex> lock(map_.mutex());
    if (map_.epoch() != epoch) {
      outcome = Attempt::Stale;  // moved as a whole while local mapping finished its keyframe
    } else if (kf->bad || loop->bad) {
      event.accepted = false;  // culled while local mapping finished its keyframe
    } else {
      detail::LoopMatch match;
      match.accepted = true;
      match.loop = loop;
      match.T_cw = T_cw;
      match.matches = std::move(matches);
      match.inliers = event.inliers;
      told_tracker = kf->T_cw;
      const bool four_dof = inertial_ && tracker_.imu_initialized();
      const auto t0 = std::chrono::steady_clock::now();
      mapper_.connect_queued();  // the keyframes local mapping has not taken yet move with the map
      detail::LoopCorrection correction = detail::correct_loop(map_, *kf, match, four_dof);
      event.correction_ms = ms_since(t0);
      event.move_ms = correction.move_ms;
      event.merge_ms = correction.merge_ms;
      event.fuse_ms = correction.fuse_ms;
      event.connections_ms = correction.connections_ms;
      const auto t1 = std::chrono::steady_clock::now();
      graph_input = std::move(correction.graph);
      graph = std::make_unique<detail::EssentialGraphSnapshot>(detail::gather_essential_graph(map_, graph_input));
      event.essential_graph_ms = ms_since(t1);
      // Threaded, tracking goes on during the solve: it follows the group's move now. Sequential,
      // nothing tracks meanwhile and the tracker hears of the whole correction once.
      if (threaded_) {
        tracker_.on_map_corrected(kf->T_cw.inverse() * told_tracker);
        told_tracker = kf->T_cw;
      }
    }
  }
  if (graph) {
    const detail::EssentialGraphSolution solution = detail::solve_essential_graph(*graph);  // unlocked
    event.essential_graph_solve_ms = solution.ms;
    if (detail::seams::after_essential_graph_solve) detail::seams::after_essential_graph_solve(map_);
    std::lock_guard<std::mutex> lock(map_.mutex());
    const auto t2 = std::chrono::steady_clock::now();
    if (!detail::apply_essential_graph(map_, *graph, solution) && map_.keyframes().count(loop) != 0) {
      // The map moved as a whole meanwhile: the solution is in an old world. The graph's relative
      // poses are not; it is solved again on the map as it is now, under the lock.
      for (auto& [corrected_kf, pose] : graph_input.corrected) pose = corrected_kf->T_cw;
      detail::optimize_essential_graph(map_, graph_input);
      std::lock_guard<std::mutex> stats_lock(mutex_);
      ++stats_.essential_graphs_redone;
    }
    tracker_.on_map_corrected(kf->T_cw.inverse() * told_tracker);
    event.essential_graph_ms += ms_since(t2);
    consistency_.reset();
    last_loop_kf_ = kf->id;
    any_loop_ = true;
  }
  mapper_.release();
  if (outcome == Attempt::Done && event.accepted) start_global_ba(loop->id);
  return outcome;
}

void LoopCloser::stop_global_ba() {
  abort_ba_ = true;
  if (ba_thread_.joinable()) ba_thread_.join();
  abort_ba_ = false;
}

void LoopCloser::start_global_ba(std::uint64_t loop_kf_id) {
  if (!threaded_) {
    global_ba(loop_kf_id);
    return;
  }
  ba_thread_ = std::thread([this, loop_kf_id] { global_ba(loop_kf_id); });
}

void LoopCloser::global_ba(std::uint64_t loop_kf_id) {
  std::unique_ptr<detail::GlobalBaSnapshot> snapshot;
  {
    std::lock_guard<std::mutex> lock(map_.mutex());
    snapshot = std::make_unique<detail::GlobalBaSnapshot>(detail::gather_global_ba(map_, loop_kf_id));
  }
  const detail::GlobalBaSolution solution =
      detail::solve_global_ba(*snapshot, params_.global_ba_iterations, threaded_ ? &abort_ba_ : nullptr);
  bool applied = false;
  if (!solution.aborted) {
    mapper_.request_stop();
    mapper_.wait_until_stopped();
    {
      std::lock_guard<std::mutex> lock(map_.mutex());
      mapper_.connect_queued();  // queued keyframes then follow their parent's correction
      applied = detail::apply_global_ba(map_, *snapshot, solution);
    }
    mapper_.release();
  }
  std::lock_guard<std::mutex> lock(mutex_);
  ++stats_.global_ba_runs;
  stats_.global_ba_aborted += solution.aborted ? 1 : 0;
  stats_.global_ba_applied += applied ? 1 : 0;
}

}  // namespace orbgpu::slam
