#pragma once
// Local mapping (ORB-SLAM's LocalMapping): for each new keyframe, its observations and
// covisibility links, culling of recent map points, triangulation of new points with covisible
// keyframes, fusion of duplicates, local bundle adjustment and culling of redundant keyframes.
//
// The mapper owns its keyframe queue. Threaded, its own thread takes keyframes from the queue
// and locks the map only around the steps that read or write it (the bundle adjustment's solve
// runs unlocked); sequential, insert() processes the keyframe at once in the caller's thread,
// so the result depends only on the input. Others can stop it between keyframes (request_stop /
// release, as loop closing needs) and interrupt a running bundle adjustment.
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "orbgpu/slam/map.hpp"

namespace orbgpu::slam {

class LocalBundleAdjustment;

struct LocalMappingStats {
  int new_points = 0, culled_points = 0, fused = 0, culled_keyframes = 0, ba_outliers = 0;
  bool ba_interrupted = false, ba_stale = false;
};

// Wall-clock time the mapper spent on keyframes (both modes), for the run's summary.
struct LocalMappingTimes {
  int keyframes = 0;
  double total_ms = 0;
  double max_ms = 0;
};

class LocalMapper {
 public:
  // Called under the map lock after each keyframe's local mapping (e.g. the IMU initialization).
  using KeyFrameHook = std::function<void(KeyFrame*)>;

  LocalMapper(Map& map, bool threaded);
  ~LocalMapper();
  LocalMapper(const LocalMapper&) = delete;
  LocalMapper& operator=(const LocalMapper&) = delete;

  void set_keyframe_hook(KeyFrameHook hook) { hook_ = std::move(hook); }
  // Stereo-inertial: keyframe culling keeps the inertial chain short (a keyframe whose
  // neighbours are more than max_gap_s apart stays), and, once the IMU is initialized (set from
  // the hook), local BA adds the inertial terms over the chain's last `window` keyframes.
  void set_inertial_chain(double max_gap_s) { chain_max_gap_s_ = max_gap_s; }
  // Map reuse: keyframes with ids below `count` came from a loaded map, their timestamps from
  // another recording. Culling does not compare them with this run's: a keyframe whose chain
  // neighbours come from different recordings counts as one whose neighbours are too far apart.
  void set_loaded_keyframes(std::uint64_t count) { loaded_keyframes_ = count; }
  void set_inertial_ba(bool on, int window) {
    inertial_ba_ = on;
    inertial_window_ = window;
  }

  // Queues a keyframe (threaded) or processes it now (sequential). Threaded, the caller may hold
  // the map's mutex (tracking queues its keyframe under it); sequential, it must not (the mapper
  // locks it).
  void insert(KeyFrame* kf);
  int queued() const;
  // No keyframe queued or in hand.
  bool idle() const;
  // Waits until every queued keyframe is processed (returns at once in sequential mode).
  void flush();

  // The mapper finishes the keyframe in hand and then waits; wait_until_stopped() returns once it
  // waits (at once in sequential mode, and when it is idle). release() lets it continue.
  void request_stop();
  void wait_until_stopped();
  void release();
  // Ends a running bundle adjustment at its next iteration (its result so far is kept).
  void interrupt_ba() { interrupt_ba_ = true; }
  // Before a loop correction (ORB-SLAM3's LoopClosing empties local mapping's queue first), with
  // the mapper stopped and the map's mutex held: the queued keyframes get their first step now
  // (observations of their points, connections, spanning-tree parent; they join the active map),
  // so the correction moves them and their new points with the rest of the map. They stay
  // queued for the rest of their local mapping, which then skips that step.
  void connect_queued();

  // Forgets queued keyframes and recent points (the map was reset). Threaded: call after flush().
  void reset();
  LocalMappingStats last_stats() const;
  LocalMappingTimes times() const;

 private:
  void run();
  void process(KeyFrame* kf, bool more_queued);
  // The first step of a keyframe: observations, connections, into the active map. Returns the
  // points tracking created with it (the recent points to check).
  std::vector<MapPoint*> connect(KeyFrame* kf);
  void cull_recent_points();
  void create_new_points();
  void search_in_neighbours();
  void cull_keyframes();

  Map& map_;
  const bool threaded_;
  KeyFrameHook hook_;
  double chain_max_gap_s_ = 0;  // 0: no inertial chain
  std::uint64_t loaded_keyframes_ = 0;
  bool inertial_ba_ = false;
  int inertial_window_ = 10;
  KeyFrame* current_ = nullptr;
  std::deque<MapPoint*> recent_;
  // Queued keyframes connect_queued() connected, with their recent points (map lock).
  std::map<KeyFrame*, std::vector<MapPoint*>, ById<KeyFrame>> connected_early_;
  LocalMappingStats work_;   // of the keyframe in hand (map lock)
  LocalMappingStats stats_;  // of the last keyframe done (queue lock)
  LocalMappingTimes times_;
  std::atomic<bool> interrupt_ba_{false};

  mutable std::mutex queue_mutex_;
  std::condition_variable queue_cv_, state_cv_;
  std::deque<KeyFrame*> queue_;
  bool busy_ = false, finish_ = false, stop_requested_ = false, stopped_ = false;
  std::thread thread_;
};

}  // namespace orbgpu::slam
