#pragma once
// Loop closing (ORB-SLAM3's LoopClosing for stereo and stereo-inertial): each keyframe after its
// local mapping is queried against the keyframe database for loop candidates (its covisible
// keyframes excluded), a candidate is kept through the temporal consistency check, verified
// geometrically (SE(3): bag-of-words matches, Horn in RANSAC, guided matching of the candidate's
// covisible group, >= 40 inliers, confirmed in a covisible keyframe of the current one placed by
// that pose; one lacking only the confirmation is verified again after the next two keyframes),
// and an accepted loop is corrected: local mapping stopped, the
// current group moved onto the loop and its duplicates fused, the loop edge added, the essential
// graph optimized (solved on a copy without the map's mutex, applied under it with keyframes made
// meanwhile moved with their parent), then a global bundle adjustment (aborted and restarted by a
// newer loop).
//
// With a CNN global descriptor (--place-recognition cnn, docs/vpr.md) the candidate step is the
// retriever with the adaptive gate instead of the keyframe database: the descriptor of each
// keyframe's left image is computed in the closer's thread (not under the map's lock), scored
// against the past keyframes but the last 20, and the top 5 survivors above the gate's threshold
// (neither culled nor covisible with the keyframe) go straight to the same verification as BoW
// candidates: the gate replaces the temporal consistency check too.
//
// Detection holds the map's mutex only for the candidate step; each candidate is verified on a
// copy of what it reads (detail::LoopSnapshot) without the mutex, so tracking does not wait for
// it, and the result is applied only if the map's epoch is still the one of the copy (else the
// verification is redone on a new copy, at most kMaxAttempts times in all). Changes by local
// mapping that keep the epoch (local BA, culling, fusion) may happen meanwhile, as in ORB-SLAM3,
// whose loop detection runs beside local mapping.
//
// Threaded, the closer takes keyframes from its own queue in its own thread and the global BA
// runs in another; sequential, run_queued() does all of it in the caller's thread, so the result
// depends only on the input.
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "orbgpu/place/global_retriever.hpp"
#include "orbgpu/place/loop_consistency.hpp"
#include "orbgpu/slam/local_mapper.hpp"
#include "orbgpu/slam/map.hpp"
#include "orbgpu/slam/relocalizer.hpp"
#include "orbgpu/vpr/global_descriptor.hpp"

namespace orbgpu::slam {

class Tracker;

// One verified candidate (accepted or not).
struct LoopEvent {
  std::uint64_t frame = 0;          // the frame of the current keyframe
  std::uint64_t keyframe = 0;       // the current keyframe
  std::uint64_t loop_keyframe = 0;  // the candidate it was verified against
  int bow_matches = 0;              // matches by vocabulary node
  int ransac_inliers = 0;           // of Horn's SE(3) in RANSAC on them
  int inliers = 0;                  // after guided matching (0 when an earlier step failed)
  // Covisible keyframes of the current one that matched the candidate group where the loop's
  // pose puts them (ORB-SLAM3's verification of the common region; 0 below 40 inliers).
  int confirmations = 0;
  // 0: verified when `keyframe` was queried; n: verified again at the n-th keyframe after it,
  // since the first verification lacked only confirmations (its covisible keyframes now include
  // the newer ones).
  int retry = 0;
  bool accepted = false;
  // How far the loop would move the current camera centre, and whether that was more than
  // travelled distance allows (rejected: a look-alike place, not a revisit); 0 where the
  // verification found no pose.
  double jump_m = 0;
  bool implausible = false;
  // The tilt (rad) of the world's correction; stereo-inertial with the IMU initialized a loop
  // tilting gravity by more than detail::kMaxLoopTiltRad is refused (ORB-SLAM3's check).
  double tilt_rad = 0;
  bool tilted = false;
  double ms = 0;                    // wall clock of the verification (and correction when accepted)
  // How long the map's mutex (which tracking needs) was held: to copy what the verification
  // reads (the verification itself runs on the copy), and, for an accepted loop, to move the
  // current group and fuse its points (fuse_ms of it the fusion), and to copy the essential graph
  // and apply its solution.
  double snapshot_ms = 0, correction_ms = 0, fuse_ms = 0, essential_graph_ms = 0;
  // The correction's other steps (in correction_ms): moving the group and its points, merging the
  // verified matches into the current keyframe, and the group's connections (listed before the
  // fusion with the loop side's points gathered, updated after it, the new links found).
  double move_ms = 0, merge_ms = 0, connections_ms = 0;
  // The essential graph's solve, on a copy without the map's mutex (not in essential_graph_ms).
  double essential_graph_solve_ms = 0;
};

// One keyframe's query of the CNN retriever.
struct RetrieverQuery {
  std::uint64_t keyframe = 0;
  double threshold = 0;    // the gate's threshold the query was judged by
  double best_score = 0;   // the best cosine over the scored keyframes (0 when none was scored)
  std::size_t scored = 0;  // past keyframes scored: all but the last 20 added
  std::vector<place::RetrievalMatch> survivors;  // at or above the threshold, best first, at most 5
  double descriptor_ms = 0;  // wall clock of the keyframe's descriptor
};

// What the CNN retriever did (enabled only with a global descriptor).
struct RetrieverStats {
  bool enabled = false;
  std::string model;        // the descriptor's name, with its backend
  int dimension = 0;
  std::size_t exclude_recent = 0, top_k = 0;  // delta and K
  int described = 0;        // keyframes whose descriptor was computed
  double descriptor_ms = 0; // their total wall clock
  int without_descriptor = 0;  // keyframes without an image (from a map file) or with a zero descriptor
  int descriptor_errors = 0;   // descriptors that threw (counted in without_descriptor too); the run goes on with BoW's
  std::string first_descriptor_error;  // what the first of them said
  int survivors = 0;        // summed over the queries
  int candidates = 0;       // survivors passed on (neither culled nor covisible), summed
  int accepted = 0;         // loops accepted at a retriever candidate
  int relocalization_queries = 0, relocalization_candidates = 0;  // lost frames described, keyframes offered
  std::vector<RetrieverQuery> queries;  // in keyframe order
};

struct LoopClosingStats {
  int queries = 0;     // keyframes queried
  int candidates = 0;  // candidates the database returned, summed over the queries
  int detected = 0;    // candidates that passed the consistency check (verified)
  int accepted = 0;    // loops closed
  int global_ba_runs = 0, global_ba_aborted = 0, global_ba_applied = 0;
  // Verifications run again because the map moved as a whole (a loop correction, a global BA,
  // the IMU initialization) while they ran on their copy.
  int verifications_redone = 0;
  // Essential graphs solved again under the lock because the map moved as a whole during their
  // solve on a copy (the solution was in an old world).
  int essential_graphs_redone = 0;
  std::vector<LoopEvent> events;
  RetrieverStats retriever;
};

struct LoopClosingParams {
  int min_keyframes = 10;        // ORB-SLAM: no loop detection in a map with fewer keyframes,
  int keyframes_between = 10;    // nor within this many keyframes of the last closed loop
  int global_ba_iterations = 10;
  place::RetrieverParams retriever;  // with a CNN global descriptor: delta, K and the gate
};

class LoopCloser {
 public:
  // `relocalizer` holds the keyframe database (its keyframes added by tracking) and the
  // vocabulary; `inertial`: stereo-inertial run (the correction is 4-DoF once the IMU is initialized).
  // `descriptor`: the CNN global descriptor for the retriever's candidate step (null: BoW);
  // `frame_descriptor`: another instance of the same model for relocalization_candidates() (it
  // runs in the tracking thread, or threaded in SlamSystem's lost-frame describer; null: none).
  LoopCloser(Map& map, LocalMapper& mapper, Tracker& tracker, const Relocalizer& relocalizer, bool threaded,
             bool inertial, LoopClosingParams params = {}, std::unique_ptr<vpr::GlobalDescriptor> descriptor = nullptr,
             std::unique_ptr<vpr::GlobalDescriptor> frame_descriptor = nullptr);
  ~LoopCloser();
  LoopCloser(const LoopCloser&) = delete;
  LoopCloser& operator=(const LoopCloser&) = delete;

  // Queues a keyframe that local mapping has finished (any thread; from the mapper's hook).
  void insert(KeyFrame* kf);
  // Sequential mode: processes the queued keyframes now (threaded mode: does nothing).
  void run_queued();
  // Waits until the queue is empty and no global BA runs.
  void flush();
  // Forgets the queue and the consistency state (the map was reset; after flush()).
  void reset();
  LoopClosingStats stats() const;
  // Whether keyframes need KeyFrame::place_image (a global descriptor is in use).
  bool uses_images() const { return descriptor_ != nullptr; }
  // A lost frame's descriptor of its left image, for Frame::place_descriptor (one thread at
  // a time, without the map's lock: on a CPU it takes as long as a keyframe's); empty without a
  // frame descriptor or an image, while the retriever holds no keyframe, or when the network
  // throws (counted in the stats).
  std::vector<float> describe_lost_frame(const cv::Mat& left_image);
  // Relocalization of a lost frame (the tracker, under the map's lock): the keyframes of the
  // retriever scoring at least the gate's threshold against frame.place_descriptor, the last
  // delta included, best first, at most K; empty without a descriptor.
  std::vector<place::KeyframeId> relocalization_candidates(const Frame& frame);

 private:
  // Stale: the map's epoch changed since the verification's copy; nothing was applied.
  enum class Attempt { Done, Stale };
  static constexpr int kMaxAttempts = 3;

  void run();
  void process(KeyFrame* kf);
  // The keyframe's descriptor from its place_image (released), computed without the map's lock;
  // empty when it has no image or the network gave a zero vector.
  std::vector<float> describe(KeyFrame* kf);
  void record_descriptor_error(const std::string& what);
  // A new, empty retriever (a new map; with descriptor_ only).
  void restart_retriever();
  // The retriever's candidates for `kf` (under the map's lock); records the query.
  std::vector<place::KeyframeId> retriever_candidates(const KeyFrame& kf, std::vector<float> descriptor,
                                                      double descriptor_ms);
  // Verifies a (pinned) candidate and closes the loop when accepted; records the event. Sets
  // `unconfirmed` when the loop passed all but the covisible keyframes' confirmation.
  bool verify_and_close(KeyFrame* kf, KeyFrame* candidate, int retry, bool& unconfirmed);
  // A loop that lacked only confirmations is verified again at the next kMaxRetries keyframes
  // (pinned meanwhile), as ORB-SLAM3 goes on verifying a common region in new keyframes.
  bool retry_pending();
  void drop_pending();
  static constexpr int kMaxRetries = 2;
  // `unconfirmed`: the verification lacked only the covisible keyframes' confirmation.
  Attempt attempt_loop(KeyFrame* kf, KeyFrame* candidate, LoopEvent& event, bool& unconfirmed);
  Attempt close(KeyFrame* kf, KeyFrame* loop, std::vector<MapPoint*> matches, const Rigid3& T_cw, std::uint64_t epoch,
                LoopEvent& event);
  void start_global_ba(std::uint64_t loop_kf_id);
  void global_ba(std::uint64_t loop_kf_id);
  void stop_global_ba();

  Map& map_;
  LocalMapper& mapper_;
  Tracker& tracker_;
  const Relocalizer& relocalizer_;
  const bool threaded_, inertial_;
  const LoopClosingParams params_;
  place::LoopConsistency consistency_;
  std::uint64_t last_loop_kf_ = 0;
  struct PendingLoop {
    KeyFrame* keyframe = nullptr;
    KeyFrame* candidate = nullptr;
    int retries = 0;
  };
  PendingLoop pending_;  // keyframe null: none
  bool any_loop_ = false;
  int map_count_ = 1;
  std::unique_ptr<vpr::GlobalDescriptor> descriptor_, frame_descriptor_;
  std::unique_ptr<place::GlobalRetriever> retriever_;  // with descriptor_; emptied for a new map

  mutable std::mutex mutex_;  // queue, stats, busy_
  std::condition_variable cv_;
  std::deque<KeyFrame*> queue_;
  bool busy_ = false, finish_ = false;
  LoopClosingStats stats_;
  std::thread thread_;

  std::atomic<bool> abort_ba_{false};
  std::atomic<bool> ba_running_{false};
  std::thread ba_thread_;
};

}  // namespace orbgpu::slam
