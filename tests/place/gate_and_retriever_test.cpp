// The adaptive gate on synthetic score streams, and retrieval by global descriptors.
#include <cmath>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "orbgpu/place/adaptive_gate.hpp"
#include "orbgpu/place/global_descriptor.hpp"
#include "orbgpu/place/global_retriever.hpp"

namespace orbgpu::place {
namespace {

TEST(AdaptiveGate, IsTheLowerBoundUntilTenScores) {
  AdaptiveGate gate;
  for (int i = 0; i < 9; ++i) {
    gate.record(0.99);
    EXPECT_EQ(gate.threshold(), 0.75);
  }
  gate.record(0.99);  // mean 0.99, sigma 0: clipped to the upper bound
  EXPECT_EQ(gate.count(), 10u);
  EXPECT_EQ(gate.threshold(), 0.95);
}

TEST(AdaptiveGate, MeanPlusThreeSigmaBetweenTheBounds) {
  AdaptiveGate gate;
  for (int i = 0; i < 10; ++i) gate.record(i % 2 ? 0.8 : 0.7);  // mean 0.75, population sigma 0.05
  EXPECT_NEAR(gate.mean(), 0.75, 1e-12);
  EXPECT_NEAR(gate.stddev(), 0.05, 1e-12);
  EXPECT_NEAR(gate.threshold(), 0.9, 1e-12);
  EXPECT_FALSE(gate.passes(0.89));
  EXPECT_TRUE(gate.passes(0.91));
}

TEST(AdaptiveGate, LowScoresClipToTheLowerBound) {
  AdaptiveGate gate;
  for (int i = 0; i < 50; ++i) gate.record(0.1 + 0.004 * i);  // 0.1 .. 0.296
  EXPECT_LT(gate.mean() + 3 * gate.stddev(), 0.75);
  EXPECT_EQ(gate.threshold(), 0.75);
}

TEST(AdaptiveGate, AliasingRaisesTheThresholdAboveTheAliases) {
  // Repeated textures: every query finds a look-alike at 0.84 .. 0.88.
  AdaptiveGate gate;
  for (int i = 0; i < 40; ++i) gate.record(0.84 + 0.01 * (i % 5));
  const double tau = gate.threshold();
  EXPECT_GT(tau, 0.88);
  EXPECT_LE(tau, 0.95);
  EXPECT_FALSE(gate.passes(0.88));  // an alias
  EXPECT_TRUE(gate.passes(0.97));   // a true revisit
}

TEST(AdaptiveGate, BadInput) {
  EXPECT_THROW(AdaptiveGate(GateParams{3.0, 0.9, 0.8, 10}), std::invalid_argument);
  EXPECT_THROW(AdaptiveGate(GateParams{-1.0, 0.75, 0.95, 10}), std::invalid_argument);
  AdaptiveGate gate;
  EXPECT_THROW(gate.record(std::nan("")), std::invalid_argument);
  EXPECT_EQ(gate.count(), 0u);
}

// A unit vector mostly along axis `a`, a little along `b`.
std::vector<float> unit(std::size_t dim, std::size_t a, std::size_t b, float mix) {
  std::vector<float> v(dim, 0.0f);
  v[a] = std::sqrt(1.0f - mix * mix);
  v[b] += mix;
  return v;
}

TEST(GlobalRetriever, ExcludesTheLastTwentyAndReturnsTheTopFive) {
  GlobalRetriever retriever(64);
  for (KeyframeId k = 0; k < 30; ++k) retriever.add(k, unit(64, k, 63, 0.0f));
  // Axis 29 is the most recent keyframe: not scored.
  Retrieval recent = retriever.query(unit(64, 29, 63, 0.0f));
  EXPECT_EQ(recent.scored, 10u);
  EXPECT_TRUE(recent.survivors.empty());
  Retrieval old = retriever.query(unit(64, 3, 63, 0.0f));
  ASSERT_EQ(old.survivors.size(), 1u);
  EXPECT_EQ(old.survivors[0].id, 3u);
  EXPECT_NEAR(old.survivors[0].score, 1.0, 1e-6);
  EXPECT_EQ(old.threshold, 0.75);

  // Eight old keyframes all close to one direction: the five best, best first, ties by id.
  GlobalRetriever many(8);
  for (KeyframeId k = 0; k < 8; ++k) many.add(100 + k, unit(8, 0, 1 + k % 7, 0.1f * static_cast<float>(k % 4)));
  for (KeyframeId k = 0; k < 20; ++k) many.add(200 + k, unit(8, 7, 6, 0.0f));
  const Retrieval top = many.query(unit(8, 0, 1, 0.0f));
  ASSERT_EQ(top.survivors.size(), 5u);
  EXPECT_EQ(top.survivors[0].id, 100u);  // mix 0: cosine 1
  EXPECT_EQ(top.survivors[1].id, 104u);  // mix 0 too: equal score, larger id
  for (std::size_t i = 1; i < top.survivors.size(); ++i)
    EXPECT_GE(top.survivors[i - 1].score, top.survivors[i].score);
}

// Relocalization ranks every stored keyframe, the most recent included, by the same threshold.
TEST(GlobalRetriever, RankAllIncludesTheRecentKeyframes) {
  GlobalRetriever retriever(64);
  for (KeyframeId k = 0; k < 30; ++k) retriever.add(k, unit(64, k % 10, 63, 0.0f));
  const std::vector<RetrievalMatch> ranked = retriever.rank_all(unit(64, 9, 63, 0.0f));
  ASSERT_EQ(ranked.size(), 3u);  // keyframes 9, 19 and 29: cosine 1, ties by id
  EXPECT_EQ(ranked[0].id, 9u);
  EXPECT_EQ(ranked[1].id, 19u);
  EXPECT_EQ(ranked[2].id, 29u);
  EXPECT_TRUE(retriever.query(unit(64, 9, 63, 0.0f)).survivors.size() == 1u) << "query() scores only keyframe 9";
  EXPECT_TRUE(retriever.rank_all(unit(64, 62, 63, 0.0f)).empty()) << "nothing reaches the threshold";
  for (KeyframeId k = 30; k < 40; ++k) retriever.add(k, unit(64, 9, 63, 0.0f));
  EXPECT_EQ(retriever.rank_all(unit(64, 9, 63, 0.0f)).size(), 5u);  // at most K
  EXPECT_THROW(retriever.rank_all(std::vector<float>(3, 0.0f)), std::invalid_argument);
}

TEST(GlobalRetriever, EachQueryAddsAllItsScoresToTheGate) {
  GlobalRetriever retriever(40);
  for (KeyframeId k = 0; k < 40; ++k) {
    const Retrieval r = retriever.query_and_add(k, unit(40, k, (k + 1) % 40, 0.0f));
    EXPECT_EQ(r.scored, k > 20 ? k - 20 : 0);
  }
  // Query k (21..39) scored k - 20 keyframes, each at cosine 0: 1 + 2 + ... + 19 scores.
  EXPECT_EQ(retriever.gate().count(), 190u);
  EXPECT_NEAR(retriever.gate().mean(), 0.0, 1e-12);
  EXPECT_EQ(retriever.gate().threshold(), 0.75);
  EXPECT_EQ(kMinLoopInliers, 10);
}

// Keyframe k of an ordinary run: a shared direction (axis 0) of weight a_k in [0.6, 0.9] and an
// axis of its own, so two of them score a_j a_k: a spread of unrelated-place scores.
std::vector<float> ordinary(std::size_t dim, std::size_t k) {
  const float a = 0.6f + 0.3f * static_cast<float>((k * 7) % 10) / 9.0f;
  return unit(dim, 1 + k, 0, a);
}

TEST(GlobalRetriever, ARevisitsHighScoresBarelyMoveTheThreshold) {
  constexpr std::size_t kDim = 96, kOrdinary = 60, kRevisits = 8;
  GlobalRetriever retriever(kDim);
  AdaptiveGate best_only;  // the gate fed with each query's best score alone, for contrast
  const auto query = [&](KeyframeId id, std::vector<float> d) {
    const Retrieval r = retriever.query_and_add(id, std::move(d));
    if (r.scored > 0) best_only.record(r.best_score);
    return r;
  };
  for (KeyframeId k = 0; k < kOrdinary; ++k) query(k, ordinary(kDim, k));
  const double before = retriever.gate().threshold();
  EXPECT_GT(before, 0.75) << "the ordinary scores must set tau above its lower bound";
  EXPECT_LT(before, 0.9);
  // The revisit: keyframes 0..7 seen again, each at cosine 0.93 (the rest of the vector on an
  // axis of its own), among the many scores of each query against the other keyframes.
  for (std::size_t j = 0; j < kRevisits; ++j) {
    std::vector<float> d = unit(kDim, 1 + kOrdinary + j, 0, 0.0f);
    const std::vector<float> old = ordinary(kDim, j);
    for (std::size_t i = 0; i < kDim; ++i) d[i] = 0.93f * old[i] + std::sqrt(1.0f - 0.93f * 0.93f) * d[i];
    const Retrieval r = query(kOrdinary + j, d);
    ASSERT_FALSE(r.survivors.empty()) << "revisit query " << j << " at tau " << r.threshold;
    EXPECT_EQ(r.survivors[0].id, j);
  }
  EXPECT_NEAR(retriever.gate().threshold(), before, 0.02);
  // Best scores alone: the revisit's own scores dominate and tau climbs past them.
  EXPECT_GT(best_only.threshold(), 0.93);
}

TEST(GlobalRetriever, BadInput) {
  EXPECT_THROW(GlobalRetriever(0), std::invalid_argument);
  GlobalRetriever retriever(4);
  EXPECT_THROW(retriever.add(1, {1.0f, 0.0f}), std::invalid_argument);               // dimension
  EXPECT_THROW(retriever.add(1, {1.0f, 1.0f, 0.0f, 0.0f}), std::invalid_argument);   // not unit
  EXPECT_THROW(retriever.add(1, {NAN, 0.0f, 0.0f, 0.0f}), std::invalid_argument);    // not finite
  retriever.add(1, {1.0f, 0.0f, 0.0f, 0.0f});
  EXPECT_THROW(retriever.add(1, {0.0f, 1.0f, 0.0f, 0.0f}), std::invalid_argument);   // repeated id
  EXPECT_THROW(retriever.query_and_add(1, {0.0f, 1.0f, 0.0f, 0.0f}), std::invalid_argument);
  EXPECT_EQ(retriever.size(), 1u);
  EXPECT_EQ(retriever.gate().count(), 0u);
}

TEST(TinyImageDescriptor, UnitLengthAndSelfSimilar) {
  const TinyImageDescriptor model(8, 6);
  EXPECT_EQ(model.dimension(), 48u);
  cv::Mat image(60, 80, CV_8UC1);
  for (int y = 0; y < image.rows; ++y)
    for (int x = 0; x < image.cols; ++x) image.at<unsigned char>(y, x) = static_cast<unsigned char>((x * 3 + y * y) % 256);
  const std::vector<float> d = model.describe(image);
  double norm2 = 0.0;
  for (float v : d) norm2 += static_cast<double>(v) * v;
  EXPECT_NEAR(norm2, 1.0, 1e-6);
  GlobalRetriever retriever(model.dimension(), RetrieverParams{0, 5, {}});
  retriever.add(1, d);
  EXPECT_NEAR(retriever.query(model.describe(image)).best_score, 1.0, 1e-6);
  const std::vector<float> flat = model.describe(cv::Mat(60, 80, CV_8UC1, cv::Scalar(9)));
  EXPECT_EQ(flat[0], 1.0f);
  EXPECT_THROW(model.describe(cv::Mat()), std::invalid_argument);
  EXPECT_THROW(model.describe(cv::Mat(60, 80, CV_8UC3)), std::invalid_argument);
  EXPECT_THROW(model.describe(cv::Mat(4, 4, CV_8UC1)), std::invalid_argument);
  EXPECT_THROW(TinyImageDescriptor(0, 4), std::invalid_argument);
}

}  // namespace
}  // namespace orbgpu::place
