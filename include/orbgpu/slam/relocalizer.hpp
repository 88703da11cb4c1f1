#pragma once
// Relocalization in the active map (ORB-SLAM2/3's Tracking::Relocalization, stereo): the
// keyframe database over the map's keyframes, candidates by bag of words, matches by vocabulary
// node, EPnP in RANSAC, pose optimization and a search by projection for more matches.
// Used by the tracker under the map's mutex.
#include <functional>
#include <memory>
#include <vector>

#include "orbgpu/place/keyframe_database.hpp"
#include "orbgpu/place/vocabulary.hpp"
#include "orbgpu/slam/frame.hpp"
#include "orbgpu/slam/map.hpp"

namespace orbgpu::slam {

// The vocabulary level of keyframes' FeatureVectors (ORB-SLAM's 4 is for a 6-level vocabulary;
// the default vocabulary has 4 levels).
constexpr int kFeatureVectorLevelsUp = 2;

struct RelocalizationParams {
  int min_bow_matches = 15;      // a candidate needs this many matches by vocabulary node
  double bow_nn_ratio = 0.75;    // their best/second-best ratio
  int min_inliers = 50;          // the pose is accepted with this many inliers
  int ransac_iterations = 300;   // EPnP RANSAC per candidate
  double ransac_confidence = 0.99;
};

class Relocalizer {
 public:
  // Throws std::invalid_argument for a null vocabulary.
  Relocalizer(Map& map, std::shared_ptr<const place::Vocabulary> vocabulary, RelocalizationParams params = {});

  // Computes the keyframe's BowVector and FeatureVector and adds it to the database.
  void add(KeyFrame& kf);
  // Forgets every keyframe (a new map was started).
  void clear();
  std::size_t size() const { return database_.size(); }
  // The keyframe database, shared with loop detection (under the map's mutex; it may hold
  // keyframes culled since they were added).
  const place::KeyframeDatabase& database() const { return database_; }
  const std::shared_ptr<const place::Vocabulary>& vocabulary() const { return vocabulary_; }

  // Candidates from elsewhere (the CNN retriever, LoopCloser::relocalization_candidates), tried
  // before the bag-of-words ones; called under the map's lock. Null: BoW only.
  using GlobalCandidates = std::function<std::vector<place::KeyframeId>(const Frame&)>;
  void set_global_candidates(GlobalCandidates candidates) { global_candidates_ = std::move(candidates); }

  // Tries to place `frame` in the map. On success frame.T_cw is set, frame.points holds the
  // inlier matches and frame.reference the candidate it was found against; on failure the frame
  // has no matches.
  bool relocalize(Frame& frame);

 private:
  void drop_bad_keyframes();
  bool relocalize_against(KeyFrame& candidate, const place::FeatureVector& features, Frame& frame) const;

  Map& map_;
  std::shared_ptr<const place::Vocabulary> vocabulary_;
  RelocalizationParams params_;
  place::KeyframeDatabase database_;
  std::vector<KeyFrame*> keyframes_;  // those in the database, in the order they were added
  GlobalCandidates global_candidates_;
};

}  // namespace orbgpu::slam
