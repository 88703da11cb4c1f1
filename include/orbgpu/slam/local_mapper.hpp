#pragma once
// Local mapping (ORB-SLAM's LocalMapping without loop closing): for each new keyframe, its
// observations and covisibility links, culling of recent map points, triangulation of new
// points with covisible keyframes, fusion of duplicates, local bundle adjustment and culling of
// redundant keyframes. Not thread-safe: the caller serializes it with tracking (map mutex).
#include <cstdint>
#include <deque>
#include <memory>

#include "orbgpu/slam/map.hpp"

namespace orbgpu::slam {

class LocalBundleAdjustment;

struct LocalMappingStats {
  int new_points = 0, culled_points = 0, fused = 0, culled_keyframes = 0, ba_outliers = 0;
};

class LocalMapper {
 public:
  explicit LocalMapper(Map& map) : map_(map) {}

  // All steps before the bundle adjustment. `more_queued`: another keyframe waits (fusion is
  // then skipped, as in ORB-SLAM).
  void begin(KeyFrame* kf, bool more_queued);
  // The bundle adjustment's gather step, or null when it is skipped (too few keyframes, more
  // keyframes queued).
  std::unique_ptr<LocalBundleAdjustment> gather_ba(bool more_queued) const;
  // Writes the BA back (may be null) and culls redundant keyframes.
  void finish(std::unique_ptr<LocalBundleAdjustment> ba);
  // The three phases in a row (sequential mode).
  void process(KeyFrame* kf, bool more_queued = false);

  // Forgets recent points (the map was reset).
  void reset() { recent_.clear(); }
  const LocalMappingStats& last_stats() const { return stats_; }

 private:
  void process_new_keyframe();
  void cull_recent_points();
  void create_new_points();
  void search_in_neighbours();
  void cull_keyframes();

  Map& map_;
  KeyFrame* current_ = nullptr;
  std::deque<MapPoint*> recent_;
  LocalMappingStats stats_;
};

}  // namespace orbgpu::slam
