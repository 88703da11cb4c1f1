#include <random>

#include <gtest/gtest.h>

#include "orbgpu/slam/map_point.hpp"
#include "orbgpu/slam/pose_optimizer.hpp"
#include "slam_test_support.hpp"

namespace orbgpu::slam {
namespace {

using testing::make_context;

struct Scene {
  std::vector<std::unique_ptr<MapPoint>> points;
  Frame frame;
  std::vector<bool> corrupted;  // per keypoint
};

// A frame at `truth` matched to map points; `outlier_fraction` of the matches point to a wrong
// map point (gross outliers).
Scene make_scene(const Rigid3& truth, double outlier_fraction, double stereo_limit, unsigned seed) {
  std::mt19937 rng(seed);
  const auto ctx = make_context();
  std::vector<testing::ObservedPoint> obs;
  std::uniform_int_distribution<int> octave(0, 3);
  for (const auto& x : testing::random_scene(300, rng, ctx->camera))
    obs.push_back({truth.inverse() * x, testing::random_descriptor(rng), octave(rng), 0});
  std::vector<int> index_of;
  Scene s;
  auto features = testing::observe(obs, truth, *ctx, 0.7, rng, index_of, stereo_limit);
  s.frame = Frame(1, 0, ctx, features);
  s.corrupted.assign(static_cast<std::size_t>(features->size()), false);
  std::uniform_real_distribution<double> coin(0, 1);
  for (std::size_t i = 0; i < obs.size(); ++i) {
    if (index_of[i] < 0) continue;
    Eigen::Vector3d position = obs[i].position;
    if (coin(rng) < outlier_fraction) {
      position += Eigen::Vector3d(0.8, -0.5, 0.3);  // tens of pixels off
      s.corrupted[static_cast<std::size_t>(index_of[i])] = true;
    }
    s.points.push_back(std::make_unique<MapPoint>(i, position, nullptr, obs[i].descriptor));
    s.frame.points[static_cast<std::size_t>(index_of[i])] = s.points.back().get();
  }
  return s;
}

class PoseOptimization : public ::testing::TestWithParam<double> {};

TEST_P(PoseOptimization, RecoversKnownPoseDespiteNoiseAndOutliers) {
  const Rigid3 truth{so3_exp({0.05, -0.1, 0.02}), {0.2, -0.1, 0.3}};
  Scene s = make_scene(truth, 0.2, GetParam(), 11);
  s.frame.T_cw = apply_left_update(truth, {0.02, -0.015, 0.01}, {0.05, 0.04, -0.06});  // a few degrees, centimetres
  const int inliers = optimize_pose(s.frame);
  EXPECT_LT((s.frame.T_cw.centre() - truth.centre()).norm(), 0.01);
  EXPECT_LT(testing::rotation_error_deg(s.frame.T_cw, truth), 0.1);
  int flagged_good = 0, missed_bad = 0, good = 0;
  for (std::size_t i = 0; i < s.corrupted.size(); ++i) {
    if (!s.frame.points[i]) continue;
    if (s.corrupted[i]) missed_bad += s.frame.outlier[i] ? 0 : 1;
    else {
      ++good;
      flagged_good += s.frame.outlier[i] ? 1 : 0;
    }
  }
  EXPECT_EQ(missed_bad, 0);
  EXPECT_LT(flagged_good, good / 20);  // chi-square at 95 %: about 5 % of true inliers rejected
  EXPECT_EQ(inliers, good - flagged_good);
}

// All mono (no stereo) and all stereo observations.
INSTANTIATE_TEST_SUITE_P(MonoAndStereo, PoseOptimization, ::testing::Values(0.0, 1e9));

TEST(PoseOptimizationEdge, FewerThanThreeMatchesLeavePoseUntouched) {
  const Rigid3 truth;
  Scene s = make_scene(truth, 0.0, 1e9, 5);
  int kept = 0;
  for (auto& p : s.frame.points)
    if (p && ++kept > 2) p = nullptr;
  const Rigid3 before = apply_left_update(truth, {0.1, 0, 0}, {0, 0, 0});
  s.frame.T_cw = before;
  EXPECT_EQ(optimize_pose(s.frame), 0);
  EXPECT_EQ(s.frame.T_cw.R, before.R);
}

}  // namespace
}  // namespace orbgpu::slam
