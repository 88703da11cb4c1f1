#include <random>

#include <gtest/gtest.h>

#include "orbgpu/slam/triangulation.hpp"

namespace orbgpu::slam {
namespace {

Eigen::Vector2d normalized(const Rigid3& T, const Eigen::Vector3d& x) {
  const Eigen::Vector3d p = T * x;
  return {p.x() / p.z(), p.y() / p.z()};
}

TEST(Triangulation, RecoversPointsSeenFromTwoPoses) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> c(-2, 2), z(2, 10), a(-0.2, 0.2);
  for (int trial = 0; trial < 50; ++trial) {
    const Rigid3 T1{so3_exp({a(rng), a(rng), a(rng)}), {c(rng) * 0.1, c(rng) * 0.1, 0}};
    const Rigid3 T2{so3_exp({a(rng), a(rng), a(rng)}), {0.5 + c(rng) * 0.1, c(rng) * 0.1, c(rng) * 0.1}};
    const Eigen::Vector3d x(c(rng), c(rng), z(rng));
    const auto t = triangulate(normalized(T1, x), normalized(T2, x), T1, T2);
    ASSERT_TRUE(t.has_value());
    EXPECT_LT((*t - x).norm(), 1e-6 * x.norm()) << "trial " << trial;
  }
}

TEST(Triangulation, NoisyObservationsGiveNearbyPoint) {
  const Rigid3 T1;
  const Rigid3 T2{Eigen::Matrix3d::Identity(), {-0.5, 0, 0}};
  const Eigen::Vector3d x(0.3, -0.2, 4.0);
  Eigen::Vector2d x1 = normalized(T1, x), x2 = normalized(T2, x);
  x1.x() += 0.5 / 458;  // half a pixel
  x2.y() -= 0.5 / 458;
  const auto t = triangulate(x1, x2, T1, T2);
  ASSERT_TRUE(t.has_value());
  EXPECT_LT((*t - x).norm(), 0.05);
}

}  // namespace
}  // namespace orbgpu::slam
