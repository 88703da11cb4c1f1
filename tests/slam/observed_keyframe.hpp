#pragma once
// Loop-closing test scenes. add_observed_keyframe: one keyframe, a camera truly at `T_true` (believed at
// `T_estimate`) observing `points`, added to `map` with its observations. `map_points[i]` is point
// i's map point; when empty, the points are created first, at `world_of_points * position`.
#include <cstdint>
#include <memory>
#include <random>
#include <vector>

#include "orbgpu/slam/frame.hpp"
#include "orbgpu/slam/keyframe.hpp"
#include "orbgpu/slam/map.hpp"
#include "orbgpu/slam/map_point.hpp"
#include "orbgpu/slam/rigid.hpp"
#include "slam_test_support.hpp"

namespace orbgpu::slam::testing {

inline KeyFrame* add_observed_keyframe(Map& map, const std::shared_ptr<const FrameContext>& ctx, std::mt19937& rng,
                                       const Rigid3& T_true, const Rigid3& T_estimate,
                                       const std::vector<ObservedPoint>& points, std::vector<MapPoint*>& map_points,
                                       const Rigid3& world_of_points) {
  std::vector<int> index_of;
  const auto id = static_cast<std::int64_t>(map.all_keyframes().size());
  Frame f(static_cast<std::uint64_t>(id), id, ctx, observe(points, T_true, *ctx, 0.3, rng, index_of, 6.0));
  f.T_cw = T_estimate;
  KeyFrame* kf = map.create_keyframe(f);
  kf->is_root = kf->id == 0;
  if (kf->id > 0) kf->parent = map.all_keyframes().front().get();
  if (map_points.empty())
    for (const auto& o : points) map_points.push_back(map.create_point(world_of_points * o.position, kf, o.descriptor));
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (index_of[i] < 0) continue;
    map_points[i]->add_observation(kf, index_of[i]);
    kf->add_point(map_points[i], index_of[i]);
  }
  return kf;
}

// Registers every keyframe's points (normal and depth range updated first; a point seen
// by several keyframes is registered each time, which the map allows) and then the keyframes
// with their covisibility connections: the map as local mapping would have left it.
inline void register_scene(Map& map, const FrameContext& ctx) {
  for (const auto& kf : map.all_keyframes())
    for (MapPoint* p : kf->valid_points()) {
      p->update_normal_and_depth(ctx.scales);
      map.add(p);
    }
  for (const auto& kf : map.all_keyframes()) {
    kf->update_connections();
    map.add(kf.get());
  }
}

}  // namespace orbgpu::slam::testing
