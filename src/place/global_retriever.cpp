#include "orbgpu/place/global_retriever.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace orbgpu::place {

GlobalRetriever::GlobalRetriever(std::size_t dimension, RetrieverParams params)
    : dimension_(dimension), params_(params), gate_(params.gate) {
  if (dimension == 0) throw std::invalid_argument("GlobalRetriever: the descriptor dimension must be > 0");
  if (params.top_k == 0) throw std::invalid_argument("GlobalRetriever: top_k must be > 0");
}

void GlobalRetriever::check(const std::vector<float>& descriptor, const char* what) const {
  if (descriptor.size() != dimension_)
    throw std::invalid_argument(std::string(what) + ": descriptor of dimension " + std::to_string(descriptor.size()) +
                                ", the retriever's is " + std::to_string(dimension_));
  double norm2 = 0.0;
  for (float v : descriptor) {
    if (!std::isfinite(v)) throw std::invalid_argument(std::string(what) + ": descriptor value is not finite");
    norm2 += static_cast<double>(v) * v;
  }
  if (std::fabs(std::sqrt(norm2) - 1.0) > 1e-3)
    throw std::invalid_argument(std::string(what) + ": descriptor is not L2-normalized (norm " +
                                std::to_string(std::sqrt(norm2)) + ")");
}

double GlobalRetriever::score(std::size_t k, const std::vector<float>& descriptor) const {
  const float* stored = descriptors_.data() + k * dimension_;
  double dot = 0.0;
  for (std::size_t i = 0; i < dimension_; ++i) dot += static_cast<double>(stored[i]) * descriptor[i];
  return dot;
}

void GlobalRetriever::keep_best(std::vector<RetrievalMatch>& passing) const {
  std::sort(passing.begin(), passing.end(), [](const RetrievalMatch& a, const RetrievalMatch& b) {
    return a.score != b.score ? a.score > b.score : a.id < b.id;
  });
  if (passing.size() > params_.top_k) passing.resize(params_.top_k);
}

std::vector<RetrievalMatch> GlobalRetriever::rank_all(const std::vector<float>& descriptor) const {
  check(descriptor, "GlobalRetriever::rank_all");
  const double threshold = gate_.threshold();
  std::vector<RetrievalMatch> passing;
  for (std::size_t k = 0; k < ids_.size(); ++k) {
    const double dot = score(k, descriptor);
    if (dot >= threshold) passing.push_back(RetrievalMatch{ids_[k], dot});
  }
  keep_best(passing);
  return passing;
}

Retrieval GlobalRetriever::query(const std::vector<float>& descriptor) const {
  check(descriptor, "GlobalRetriever::query");
  Retrieval out;
  out.threshold = gate_.threshold();
  const std::size_t eligible = ids_.size() > params_.exclude_recent ? ids_.size() - params_.exclude_recent : 0;
  out.scored = eligible;
  std::vector<RetrievalMatch> passing;
  for (std::size_t k = 0; k < eligible; ++k) {
    const double dot = score(k, descriptor);
    if (k == 0 || dot > out.best_score) out.best_score = dot;
    if (dot >= out.threshold) passing.push_back(RetrievalMatch{ids_[k], dot});
  }
  keep_best(passing);
  out.survivors = std::move(passing);
  return out;
}

Retrieval GlobalRetriever::query_and_add(KeyframeId id, std::vector<float> descriptor) {
  if (std::find(ids_.begin(), ids_.end(), id) != ids_.end())
    throw std::invalid_argument("GlobalRetriever: keyframe " + std::to_string(id) + " is already stored");
  Retrieval result = query(descriptor);
  // Every score of the query, not only its best: a revisit's few high scores among the many
  // against the rest of the map barely move the distribution, so tau stays where it was.
  for (std::size_t k = 0; k < result.scored; ++k) gate_.record(score(k, descriptor));
  add(id, std::move(descriptor));
  return result;
}

void GlobalRetriever::add(KeyframeId id, std::vector<float> descriptor) {
  check(descriptor, "GlobalRetriever::add");
  if (std::find(ids_.begin(), ids_.end(), id) != ids_.end())
    throw std::invalid_argument("GlobalRetriever: keyframe " + std::to_string(id) + " is already stored");
  ids_.push_back(id);
  descriptors_.insert(descriptors_.end(), descriptor.begin(), descriptor.end());
}

}  // namespace orbgpu::place
