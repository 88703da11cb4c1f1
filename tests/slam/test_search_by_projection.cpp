#include <random>

#include <gtest/gtest.h>

#include "orbgpu/slam/map_point.hpp"
#include "orbgpu/slam/orb_matcher.hpp"
#include "slam_test_support.hpp"

namespace orbgpu::slam {
namespace {

using testing::ObservedPoint;

// Map points seen by a last frame; the current frame sees them again (descriptors a few bits
// off) plus, next to each, a decoy keypoint whose descriptor is much further away.
struct TwoFrames {
  std::vector<std::unique_ptr<MapPoint>> points;
  Frame last, current;
  std::vector<int> true_index;  // per map point: its keypoint in current (-1: not seen)
};

TwoFrames make_two_frames(const Rigid3& T_last, const Rigid3& T_cur, unsigned seed) {
  std::mt19937 rng(seed);
  const auto ctx = testing::make_context();
  std::vector<ObservedPoint> seen_last, seen_cur;
  std::uniform_int_distribution<int> octave(0, 2);
  for (const auto& x : testing::random_scene(250, rng, ctx->camera)) {
    const Eigen::Vector3d w = T_last.inverse() * x;
    const cv::Mat d = testing::random_descriptor(rng);
    const int o = octave(rng);
    seen_last.push_back({w, d, o, 10.0f});
    seen_cur.push_back({w, testing::flip_bits(d, 6, rng), o, 12.0f});
  }
  const std::size_t n = seen_cur.size();
  for (std::size_t i = 0; i < n; ++i) {
    // A decoy 2-3 pixels away in the current image.
    const Eigen::Vector3d pc = T_cur * seen_cur[i].position;
    const Eigen::Vector3d shifted = pc + Eigen::Vector3d(2.5 * pc.z() / 458.0, 0, 0);
    seen_cur.push_back({T_cur.inverse() * shifted, testing::flip_bits(seen_cur[i].descriptor, 60, rng), seen_cur[i].octave, 12.0f});
  }
  TwoFrames t;
  std::vector<int> last_index, cur_index;
  t.last = Frame(0, 0, ctx, testing::observe(seen_last, T_last, *ctx, 0.3, rng, last_index));
  t.last.T_cw = T_last;
  t.current = Frame(1, 1, ctx, testing::observe(seen_cur, T_cur, *ctx, 0.3, rng, cur_index));
  t.current.T_cw = T_cur;
  for (std::size_t i = 0; i < seen_last.size(); ++i) {
    t.points.push_back(std::make_unique<MapPoint>(i, seen_last[i].position, nullptr, seen_last[i].descriptor));
    MapPoint& p = *t.points.back();
    p.normal = (p.position - T_last.centre()).normalized();
    // The distance range ORB-SLAM derives from the octave the point was seen at.
    p.max_distance = (p.position - T_last.centre()).norm() * ctx->scales.scale_factors[static_cast<std::size_t>(seen_last[i].octave)];
    p.min_distance = p.max_distance / ctx->scales.scale_factors.back();
    if (last_index[i] >= 0) t.last.points[static_cast<std::size_t>(last_index[i])] = &p;
    t.true_index.push_back(last_index[i] >= 0 ? cur_index[i] : -1);
  }
  return t;
}

void expect_only_true_matches(const TwoFrames& t, int expected_min) {
  int correct = 0, wrong = 0;
  for (std::size_t i = 0; i < t.points.size(); ++i) {
    for (int k = 0; k < t.current.size(); ++k) {
      if (t.current.points[static_cast<std::size_t>(k)] != t.points[i].get()) continue;
      (k == t.true_index[i] ? correct : wrong) += 1;
    }
  }
  EXPECT_EQ(wrong, 0);
  EXPECT_GE(correct, expected_min);
}

TEST(SearchByProjection, MotionModelMatchesTheSamePointsNotTheDecoys) {
  const Rigid3 T_last;
  const Rigid3 T_cur{so3_exp({0.0, 0.02, 0.0}), {-0.05, 0.01, -0.02}};
  TwoFrames t = make_two_frames(T_last, T_cur, 7);
  int visible = 0;
  for (const int k : t.true_index) visible += k >= 0 ? 1 : 0;
  const int n = search_by_projection(t.current, t.last, 7.0);
  EXPECT_GE(n, visible * 9 / 10);
  expect_only_true_matches(t, visible * 9 / 10);
}

TEST(SearchByProjection, WrongPosePredictionFindsNothingWithinTheWindow) {
  TwoFrames t = make_two_frames(Rigid3{}, Rigid3{}, 9);
  t.current.T_cw = Rigid3{so3_exp({0.0, 0.15, 0.0}), {0, 0, 0}};  // about 70 pixels off
  EXPECT_LT(search_by_projection(t.current, t.last, 7.0), 20);
}

TEST(SearchByProjection, LocalMapPointsInFrustumAreMatched) {
  const Rigid3 T_cur{so3_exp({0.01, -0.01, 0.0}), {0.03, 0.0, 0.05}};
  TwoFrames t = make_two_frames(Rigid3{}, T_cur, 13);
  std::vector<MapPoint*> local;
  int in_view = 0;
  for (auto& p : t.points) {
    local.push_back(p.get());
    in_view += t.current.is_in_frustum(*p, 0.5) ? 1 : 0;
  }
  int visible = 0;
  for (const int k : t.true_index) visible += k >= 0 ? 1 : 0;
  EXPECT_GE(in_view, visible);
  const int n = search_by_projection(t.current, local, 1.0, 0.8);
  EXPECT_GE(n, visible * 8 / 10);
  expect_only_true_matches(t, visible * 8 / 10);
}

TEST(SearchByProjection, RotationHistogramKeepsTheDominantBins) {
  std::vector<std::vector<int>> bins(kHistoLength);
  std::vector<int> matched(100);
  for (int i = 0; i < 100; ++i) matched[static_cast<std::size_t>(i)] = i;
  for (int i = 0; i < 90; ++i) bins[3].push_back(i);          // the consistent rotation
  for (int i = 90; i < 95; ++i) bins[17].push_back(i);        // under 10 % of the peak
  for (int i = 95; i < 100; ++i) bins[static_cast<std::size_t>(20 + i - 95)].push_back(i);
  EXPECT_EQ(rotation_consistency(bins, matched), 10);
  for (int i = 0; i < 90; ++i) EXPECT_EQ(matched[static_cast<std::size_t>(i)], i);
  for (int i = 90; i < 100; ++i) EXPECT_EQ(matched[static_cast<std::size_t>(i)], -1);
}

TEST(SearchByProjection, RotationBinsWrapAround) {
  EXPECT_EQ(rotation_bin(12.0f, 10.0f), 0);    // 2 degrees: bin 0
  EXPECT_EQ(rotation_bin(10.0f, 12.0f), 0);    // -2 = 358 degrees rounds to bin 30 = bin 0
  EXPECT_EQ(rotation_bin(100.0f, 10.0f), 8);   // 90 degrees * 30 / 360 = 7.5, rounded away
}

}  // namespace
}  // namespace orbgpu::slam
