#pragma once
// The local-mapping side of stereo-inertial SLAM (private to src/slam): ORB-SLAM3's
// visual-inertial initialization once the keyframes of the stereo map span enough motion, its
// refinements 5 s and 15 s later, and the map rotated into the gravity-aligned world (z up).
// Until then the system tracks stereo-only and says why it waits; it never resets the map for it.
// Runs in the local mapper's keyframe hook, under the map lock.
#include <cstdint>
#include <mutex>
#include <string>
#include <vector>

#include "orbgpu/slam/inertial_event.hpp"
#include "orbgpu/slam/local_mapper.hpp"
#include "orbgpu/slam/map.hpp"
#include "orbgpu/slam/slam_config.hpp"
#include "orbgpu/slam/tracker.hpp"

namespace orbgpu::slam {

namespace detail {

class InertialMapping {
 public:
  InertialMapping(Map& map, Tracker& tracker, LocalMapper& mapper, const SlamConfig& config);
  void on_keyframe(KeyFrame* kf);
  // Forgets the initialization (the map was reset).
  void reset();
  // Map reuse: the loaded map's IMU was initialized at `initialized_at_ns` (keyframe time) and
  // refined `refinements` times; inertial local BA goes on from there. Call with the loaded
  // keyframes in the map: their times are the mapping run's clock, so the refinements' timer
  // goes on from the last of them made at this run's first keyframe (the time between the two
  // recordings is no inertial data).
  void restore(std::int64_t initialized_at_ns, int refinements);
  int refinements() const { return refinements_; }
  std::int64_t initialized_at_ns() const { return initialized_at_ns_; }
  std::vector<InertialEvent> events() const;

 private:
  bool initialize(KeyFrame* kf, bool refinement);
  void record(std::int64_t t, const std::string& kind, const std::string& detail);

  Map& map_;
  Tracker& tracker_;
  LocalMapper& mapper_;
  SlamConfig config_;
  bool initialized_ = false;
  int refinements_ = 0;
  std::int64_t initialized_at_ns_ = 0;
  // After restore(): the time since the initialization at the newest loaded keyframe, until the
  // first keyframe of this run moves initialized_at_ns_ onto this run's clock.
  bool rebase_pending_ = false;
  std::int64_t elapsed_at_load_ns_ = 0;
  std::string last_wait_reason_;
  mutable std::mutex events_mutex_;
  std::vector<InertialEvent> events_;
};

}  // namespace detail
}  // namespace orbgpu::slam
