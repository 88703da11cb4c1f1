#pragma once
// A private copy of what verifying one loop candidate reads: the current keyframe, the candidate
// and the candidate's covisible keyframes (poses, keypoint-to-point links, bags of words) and the
// map points they see, and the current keyframe's best covisible keyframes that confirm the loop
// (poses and features only) (positions, descriptors, distance ranges, observations among the copied
// candidate). Taken under the map's mutex (a copy of pointers and numbers; descriptors are
// shared, as the map replaces a point's descriptor, never writes into it); the verification (matching, Horn in
// RANSAC, pose optimization) then runs on it without the mutex, so tracking does not wait for it.
// Private to src/slam.
#include <cstdint>
#include <deque>
#include <unordered_map>
#include <vector>

#include "loop_verification.hpp"

namespace orbgpu::slam::detail {

class LoopSnapshot {
 public:
  // Call with the map's mutex held. `candidate` must not be culled before the result is applied
  // (pin it).
  LoopSnapshot(const Map& map, const KeyFrame& current, KeyFrame& candidate,
               int confirming_neighbours = LoopVerificationParams{}.confirming_neighbours);
  LoopSnapshot(const LoopSnapshot&) = delete;
  LoopSnapshot& operator=(const LoopSnapshot&) = delete;

  // The map's epoch when the copy was taken: a result is stale once the map's differs.
  std::uint64_t epoch() const { return epoch_; }
  // verify_loop on the copies, without the map's mutex; the result names the map's own
  // candidate keyframe and map points.
  LoopMatch verify(const LoopVerificationParams& params = {});

 private:
  KeyFrame& copy_keyframe(const KeyFrame& kf);
  MapPoint* copy_point(MapPoint* point);

  std::uint64_t epoch_;
  KeyFrame* candidate_;  // the map's
  // Deques: the copies keep their addresses as more are added.
  std::deque<KeyFrame> keyframes_;  // [0] current, [1] candidate, then its group
  std::deque<MapPoint> points_;
  std::deque<KeyFrame> neighbours_;  // without points
  // Only looked up, never iterated: the copies' order is the keyframes' keypoint order.
  std::unordered_map<const MapPoint*, MapPoint*> copy_of_;      // the map's point -> its copy
  std::unordered_map<const MapPoint*, MapPoint*> original_of_;  // a copy -> the map's point
};

}  // namespace orbgpu::slam::detail
