#pragma once
// Geometric verification of a loop candidate (ORB-SLAM's LoopClosing::ComputeSim3 with the scale
// fixed, as for stereo): matches by vocabulary node, Horn's SE(3) in RANSAC on the matched points,
// then the candidate's covisible group's points matched by projection and the pose refined, and
// the pose confirmed in the current keyframe's covisible keyframes (ORB-SLAM3's common region).
// Private to src/slam; use under the map's mutex (or on a LoopSnapshot's copies).
#include <cstdint>
#include <vector>

#include "orbgpu/slam/keyframe.hpp"
#include "orbgpu/slam/map.hpp"

namespace orbgpu::slam::detail {

struct LoopVerificationParams {
  double bow_nn_ratio = 0.75;     // SearchByBoW's best/second-best ratio for loops
  int min_bow_matches = 20;       // ORB-SLAM: a candidate needs 20 matches by vocabulary node
  int min_ransac_inliers = 20;    // Sim3Solver's minimum
  int ransac_iterations = 300;
  double projection_window = 10;  // pixels x scale: guided matching of the candidate's group
  int projection_max_distance = 50;
  int min_inliers = 40;           // ORB-SLAM accepts with >= 40 matches after projection
  // ORB-SLAM3's verification of the common region in the current keyframe's covisible keyframes:
  // the loop is accepted once this many of the `confirming_neighbours` best covisible keyframes,
  // placed by the loop's pose, match the candidate group's points by projection with at least
  // `min_confirming_inliers` inliers of their pose optimized on them. 0 confirmations: ORB-SLAM2's
  // rule, the current keyframe alone. Measured (issue 22): a false loop's neighbours kept at most
  // 30 inliers, true loops' 118-411; a keyframe at the start of a revisit may have one neighbour
  // that sees the loop's area.
  int min_confirmations = 1;
  int confirming_neighbours = 10;
  int min_confirming_inliers = 50;
  std::uint64_t seed = 0;
};

struct LoopMatch {
  bool accepted = false;
  KeyFrame* loop = nullptr;
  // The current keyframe's pose in the loop keyframe's world (the corrected pose).
  Rigid3 T_cw;
  // Per keypoint of the current keyframe: the map point of the loop side it matched (or null).
  std::vector<MapPoint*> matches;
  int bow_matches = 0, ransac_inliers = 0, inliers = 0;
  int confirmations = 0;  // covisible keyframes of the current one that confirmed the loop's pose
  bool lacks_only_confirmation = false;  // enough inliers, too few confirmations
};

// Verifies `candidate` as a loop of `current`. `current` must have its bag of words.
LoopMatch verify_loop(const KeyFrame& current, KeyFrame& candidate, const LoopVerificationParams& params = {});
// The same with the keyframes given: `group` is the candidate and its covisible keyframes that are
// not culled, in covisibility order (their points are matched by projection); `neighbours` the
// current keyframe's best covisible keyframes that are not culled, best first (those that confirm
// the loop).
LoopMatch verify_loop(const KeyFrame& current, KeyFrame& candidate, const std::vector<KeyFrame*>& group,
                      const std::vector<const KeyFrame*>& neighbours, const LoopVerificationParams& params = {});
// The candidate and its covisible keyframes that are not culled, in covisibility order.
std::vector<KeyFrame*> verification_group(KeyFrame& candidate);
// The current keyframe's `n` best covisible keyframes that are not culled, best first.
std::vector<const KeyFrame*> confirming_neighbours(const KeyFrame& current, int n);
// How many of `neighbours`, each placed where the loop's pose of `current` (corrected_T_cw) puts
// it (its pose relative to `current` kept), match at least params.min_confirming_inliers of the
// group's points by projection after their pose is optimized on them; stops at
// params.min_confirmations.
int confirm_loop(const KeyFrame& current, const Rigid3& corrected_T_cw, const std::vector<KeyFrame*>& group,
                 const std::vector<const KeyFrame*>& neighbours, const LoopVerificationParams& params);

// The distance the camera travelled from keyframe `from` to keyframe `to` (ids, from < to): the
// sum of the centre steps between the map's active keyframes in id order.
double travelled_distance(const Map& map, std::uint64_t from, std::uint64_t to);

// A plausibility gate orbgpu adds to ORB-SLAM's verification: a loop may move the current camera
// centre by at most base_m + fraction x the distance travelled since the loop keyframe. A
// look-alike place (repeated textures) can pass every geometric check but asks for a jump of its
// pattern's period. In a room-sized scene the fraction bounds little (a drone flew 40 m between
// the keyframes of issue 22's false loop: 4.2 m allowed); the covisible keyframes' confirmation
// refuses such loops, this stays as the last guard.
struct CorrectionGate {
  double base_m = 0.2;
  double fraction = 0.1;
};

bool plausible_correction(const Map& map, const KeyFrame& current, const KeyFrame& loop, const Rigid3& corrected_T_cw,
                          const CorrectionGate& gate = {});

// ORB-SLAM3's check for a gravity-aligned (inertial) map: the world's correction a loop asks for
// (the current camera's pose now -> corrected_T_cw) must be almost a pure yaw. Its rotation's
// tilt: the larger of its log's x and y components (roll and pitch about the world's axes), rad.
double correction_tilt(const Rigid3& current_T_cw, const Rigid3& corrected_T_cw);
constexpr double kMaxLoopTiltRad = 0.008;  // ORB-SLAM3's bound on both components

}  // namespace orbgpu::slam::detail
