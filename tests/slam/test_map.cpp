#include <random>

#include <gtest/gtest.h>

#include "orbgpu/slam/map.hpp"
#include "slam_test_support.hpp"

namespace orbgpu::slam {
namespace {

// Four keyframes moving right; every point is seen by all of them.
struct Chain {
  Map map;
  std::vector<KeyFrame*> kfs;
  std::vector<MapPoint*> points;
};

void build(Chain& c) {
  std::mt19937 rng(2);
  const auto ctx = testing::make_context();
  std::vector<testing::ObservedPoint> obs;
  for (const auto& x : testing::random_scene(120, rng, ctx->camera)) obs.push_back({x, testing::random_descriptor(rng), 0, 0});
  for (int k = 0; k < 4; ++k) {
    std::vector<int> index_of;
    const Rigid3 T{Eigen::Matrix3d::Identity(), {-0.05 * k, 0, 0}};
    Frame f(static_cast<std::uint64_t>(k), k, ctx, testing::observe(obs, T, *ctx, 0.0, rng, index_of));
    f.T_cw = T;
    KeyFrame* kf = c.map.create_keyframe(f);
    kf->is_root = k == 0;
    c.kfs.push_back(kf);
    if (k == 0)
      for (const auto& o : obs) c.points.push_back(c.map.create_point(o.position, kf, o.descriptor));
    for (std::size_t i = 0; i < obs.size(); ++i) {
      if (index_of[i] < 0) continue;
      // Keyframe 3 sees only the first half of the points.
      if (k == 3 && i >= obs.size() / 2) continue;
      c.points[i]->add_observation(kf, index_of[i]);
      kf->add_point(c.points[i], index_of[i]);
    }
    kf->update_connections();
  }
}

TEST(Covisibility, WeightsCountSharedPointsAndOrderNeighbours) {
  Chain c;
  build(c);
  const int all = c.kfs[0]->tracked_points(1);
  EXPECT_EQ(c.kfs[1]->weight(c.kfs[0]), all);
  EXPECT_EQ(c.kfs[0]->weight(c.kfs[3]), c.kfs[3]->tracked_points(1));
  const auto best = c.kfs[3]->best_covisibles(3);
  ASSERT_EQ(best.size(), 3u);
  EXPECT_EQ(best[0], c.kfs[0]);  // equal weights: by id
  EXPECT_EQ(c.kfs[1]->parent, c.kfs[0]);
  EXPECT_EQ(c.kfs[2]->parent, c.kfs[0]);
}

TEST(Covisibility, CulledKeyframeDetachesAndItsChildrenGetANewParent) {
  Chain c;
  build(c);
  // Make keyframe 1 the parent of keyframe 3.
  c.kfs[3]->parent->children.erase(c.kfs[3]);
  c.kfs[3]->parent = c.kfs[1];
  c.kfs[1]->children.insert(c.kfs[3]);
  const Rigid3 expected_T_cp = c.kfs[1]->T_cw * c.kfs[0]->T_cw.inverse();
  c.kfs[1]->set_bad();
  EXPECT_TRUE(c.kfs[1]->bad);
  EXPECT_NE(c.kfs[3]->parent, c.kfs[1]);
  EXPECT_FALSE(c.kfs[3]->parent->bad);
  EXPECT_EQ(c.kfs[0]->weight(c.kfs[1]), 0);
  for (const MapPoint* p : c.points) EXPECT_FALSE(p->is_in(c.kfs[1]));
  EXPECT_TRUE((c.kfs[1]->T_cp.t - expected_T_cp.t).norm() < 1e-12);
  c.kfs[0]->set_bad();  // the root stays
  EXPECT_FALSE(c.kfs[0]->bad);
}

TEST(MapPointTest, ReplaceMovesObservationsAndErasingTheLastMarksBad) {
  Chain c;
  build(c);
  MapPoint* a = c.points[0];
  MapPoint* b = c.map.create_point(a->position, c.kfs[0], a->descriptor);
  const std::size_t n = a->observations().size();
  a->replace(b);
  EXPECT_TRUE(a->bad);
  EXPECT_EQ(a->resolve(), b);
  EXPECT_EQ(b->observations().size(), n);
  for (const auto& [kf, index] : b->observations()) EXPECT_EQ(kf->points[static_cast<std::size_t>(index)], b);
  // Stereo observations count twice: erasing all but one leaves two, which is too few.
  while (b->observations().size() > 1) b->erase_observation(b->observations().begin()->first);
  EXPECT_TRUE(b->bad);
}

}  // namespace
}  // namespace orbgpu::slam
