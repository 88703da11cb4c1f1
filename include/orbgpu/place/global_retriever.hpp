#pragma once
// Place retrieval by global descriptors with the adaptive gate: cosine scores against the past
// keyframes but the most recent ones, threshold from the running score distribution, the best
// few survivors passed on to BoW geometric verification.
#include <cstddef>
#include <vector>

#include "orbgpu/place/adaptive_gate.hpp"
#include "orbgpu/place/covisibility.hpp"

namespace orbgpu::place {

/// A survivor is accepted as a loop when geometric verification finds at least this many
/// inlier matches (the caller's check).
constexpr int kMinLoopInliers = 10;

struct RetrieverParams {
  std::size_t exclude_recent = 20;  ///< delta: the last keyframes added are not scored
  std::size_t top_k = 5;            ///< K: survivors returned
  GateParams gate;
};

struct RetrievalMatch {
  KeyframeId id = 0;
  double score = 0.0;  ///< cosine similarity
};

struct Retrieval {
  /// Scored keyframes at or above the threshold, best first (ties by smaller id), at most K.
  std::vector<RetrievalMatch> survivors;
  double threshold = 0.0;          ///< the gate's threshold this query was judged by
  std::size_t scored = 0;          ///< past keyframes scored (all but the last delta)
  double best_score = 0.0;         ///< the best of them; meaningful when scored > 0
};

class GlobalRetriever {
 public:
  /// Throws std::invalid_argument for dimension 0 or top_k 0.
  explicit GlobalRetriever(std::size_t dimension, RetrieverParams params = {});

  /// Scores `descriptor` against every stored keyframe but the last exclude_recent added and
  /// keeps those passing the current threshold. No state changes.
  Retrieval query(const std::vector<float>& descriptor) const;
  /// query(), then every score the query computed (against all but the last exclude_recent
  /// keyframes, in insertion order) enters the gate's distribution, then the keyframe is stored.
  /// So the distribution is all scores of every earlier query, and a query is judged by the
  /// scores before it.
  Retrieval query_and_add(KeyframeId id, std::vector<float> descriptor);
  /// Relocalization: the stored keyframes, the last exclude_recent included, scoring at least the
  /// current threshold against `descriptor`, best first (ties by smaller id), at most K. No state
  /// changes.
  std::vector<RetrievalMatch> rank_all(const std::vector<float>& descriptor) const;
  /// Stores a keyframe without a query. Throws std::invalid_argument for a repeated id or a
  /// descriptor of the wrong dimension, not finite, or not of unit length (within 1e-3).
  void add(KeyframeId id, std::vector<float> descriptor);

  std::size_t size() const noexcept { return ids_.size(); }
  std::size_t dimension() const noexcept { return dimension_; }
  const AdaptiveGate& gate() const noexcept { return gate_; }

 private:
  void check(const std::vector<float>& descriptor, const char* what) const;
  double score(std::size_t k, const std::vector<float>& descriptor) const;
  void keep_best(std::vector<RetrievalMatch>& passing) const;

  std::size_t dimension_;
  RetrieverParams params_;
  AdaptiveGate gate_;
  std::vector<KeyframeId> ids_;     // in insertion order
  std::vector<float> descriptors_;  // ids_.size() x dimension_
};

}  // namespace orbgpu::place
