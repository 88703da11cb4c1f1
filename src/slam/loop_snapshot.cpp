#include "loop_snapshot.hpp"

#include "orbgpu/slam/map_point.hpp"

namespace orbgpu::slam::detail {

LoopSnapshot::LoopSnapshot(const Map& map, const KeyFrame& current, KeyFrame& candidate, int confirming_neighbours)
    : epoch_(map.epoch()), candidate_(&candidate) {
  copy_keyframe(current).feature_vector = current.feature_vector;
  KeyFrame& loop = copy_keyframe(candidate);
  loop.feature_vector = candidate.feature_vector;
  // The verification asks a point where the candidate sees it (the other keyframes' records
  // are not read).
  for (std::size_t i = 0; i < candidate.points.size(); ++i) {
    const MapPoint* p = candidate.points[i];
    if (!p) continue;
    const int index = p->index_in(&candidate);
    if (index >= 0) loop.points[i]->add_observation(&loop, index);
  }
  const std::vector<KeyFrame*> group = verification_group(candidate);
  for (std::size_t k = 1; k < group.size(); ++k) copy_keyframe(*group[k]);
  for (const KeyFrame* kf : detail::confirming_neighbours(current, confirming_neighbours)) {
    Frame frame(kf->frame_id, kf->timestamp_ns, kf->ctx, kf->features);
    frame.T_cw = kf->T_cw;
    neighbours_.emplace_back(kf->id, frame);
  }
}

KeyFrame& LoopSnapshot::copy_keyframe(const KeyFrame& kf) {
  Frame frame(kf.frame_id, kf.timestamp_ns, kf.ctx, kf.features);
  frame.T_cw = kf.T_cw;
  KeyFrame& copy = keyframes_.emplace_back(kf.id, frame);
  copy.bad = kf.bad;
  for (std::size_t i = 0; i < kf.points.size(); ++i)
    if (kf.points[i]) copy.points[i] = copy_point(kf.points[i]);
  return copy;
}

MapPoint* LoopSnapshot::copy_point(MapPoint* point) {
  const auto found = copy_of_.find(point);
  if (found != copy_of_.end()) return found->second;
  MapPoint* copy = &points_.emplace_back(point->id, point->position, nullptr, point->descriptor);
  copy->normal = point->normal;
  copy->min_distance = point->min_distance;
  copy->max_distance = point->max_distance;
  copy->first_kf_id = point->first_kf_id;
  copy->bad = point->bad;
  copy_of_.emplace(point, copy);
  original_of_.emplace(copy, point);
  return copy;
}

LoopMatch LoopSnapshot::verify(const LoopVerificationParams& params) {
  std::vector<KeyFrame*> group;
  for (std::size_t k = 1; k < keyframes_.size(); ++k) group.push_back(&keyframes_[k]);
  std::vector<const KeyFrame*> neighbours;
  for (const KeyFrame& kf : neighbours_) neighbours.push_back(&kf);
  LoopMatch match = verify_loop(keyframes_[0], keyframes_[1], group, neighbours, params);
  match.loop = candidate_;
  for (MapPoint*& p : match.matches)
    if (p) p = original_of_.at(p);
  return match;
}

}  // namespace orbgpu::slam::detail
