// arith::fast_atan2_deg against cv::fastAtan2, compared as binary32 bit patterns (algorithm 3.7).
#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include "orbgpu/arith/orientation.hpp"
#include "stages/stage_test_support.hpp"

namespace orbgpu::test {
namespace {

constexpr int kMomentLimit = 624240;  // |m01|, |m10| of a radius-15 patch of 8-bit pixels

std::string atan_difference(float y, float x) {
  const float expected = cv::fastAtan2(y, x);
  const float actual = arith::fast_atan2_deg(y, x);
  if (arith::float_to_bits(expected) == arith::float_to_bits(actual)) return {};
  std::ostringstream os;
  os.precision(9);
  os << "fastAtan2(" << y << ", " << x << "): expected " << expected << " got " << actual;
  return os.str();
}

TEST(FastAtan2, RandomMoments) {
  Rng rng(51);
  int cases = 0;
  for (int i = 0; i < 2000000; ++i) {
    const int y = uniform_int(rng, -kMomentLimit, kMomentLimit);
    const int x = uniform_int(rng, -kMomentLimit, kMomentLimit);
    ASSERT_EQ(atan_difference(static_cast<float>(y), static_cast<float>(x)), "");
    ++cases;
  }
  // Small moments (flat patches) are common in real images.
  for (int i = 0; i < 500000; ++i) {
    const int y = uniform_int(rng, -300, 300), x = uniform_int(rng, -300, 300);
    ASSERT_EQ(atan_difference(static_cast<float>(y), static_cast<float>(x)), "");
    ++cases;
  }
  EXPECT_EQ(cases, 2500000);
}

TEST(FastAtan2, AxesDiagonalsAndNearDiagonals) {
  for (int v = 0; v <= kMomentLimit; v = v < 1000 ? v + 1 : v + 997) {
    const float f = static_cast<float>(v);
    for (const float s : {1.f, -1.f}) {
      ASSERT_EQ(atan_difference(0.f, s * f), "");
      ASSERT_EQ(atan_difference(s * f, 0.f), "");
      for (const float t : {1.f, -1.f}) {
        ASSERT_EQ(atan_difference(s * f, t * f), "");
        ASSERT_EQ(atan_difference(s * f, t * (f + 1)), "");
        ASSERT_EQ(atan_difference(s * (f + 1), t * f), "");
      }
    }
  }
  ASSERT_EQ(atan_difference(0.f, 0.f), "");
  ASSERT_EQ(atan_difference(-0.f, 0.f), "");
  ASSERT_EQ(atan_difference(0.f, -0.f), "");
  ASSERT_EQ(atan_difference(-0.f, -0.f), "");
  EXPECT_EQ(arith::float_to_bits(arith::fast_atan2_deg(0.f, 0.f)), 0u);
}

TEST(FastAtan2, ResultInRange) {
  Rng rng(52);
  for (int i = 0; i < 100000; ++i) {
    const float a = arith::fast_atan2_deg(static_cast<float>(uniform_int(rng, -kMomentLimit, kMomentLimit)),
                                          static_cast<float>(uniform_int(rng, -kMomentLimit, kMomentLimit)));
    ASSERT_GE(a, 0.f);
    ASSERT_LT(a, 360.f);
  }
}

}  // namespace
}  // namespace orbgpu::test
