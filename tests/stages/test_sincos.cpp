// arith::glibc_sincosf against glibc's own sinf/cosf (std::sin/std::cos of a float), bitwise
// (algorithm appendix A), on the radians the pipeline produces: fl(angle * FPI), angle in [0, 360).
//
// Beyond 2*pi the port matches glibc's SSE2 build only: on FMA CPUs glibc's ifunc selects
// __sincosf_fma, whose range reduction x - n*pi/2 is contracted into one fma, and near
// multiples of pi/2 past 2*pi (e.g. theta = 17.2787437 = 11*pi/2) the results differ by an ulp.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "orbgpu/arith/brief.hpp"
#include "orbgpu/arith/sincos.hpp"
#include "stages/stage_test_support.hpp"

namespace orbgpu::test {
namespace {

// Counts mismatches and keeps the first, so one failure reports without stopping a sweep.
struct SinCosCheck {
  long long checked = 0, mismatches = 0;
  std::string first;

  void operator()(float value) {
    ++checked;
    const volatile float opaque = value;  // keeps GCC from folding std::sin with MPFR
    const float theta = opaque;
    const float s = std::sin(theta), c = std::cos(theta);
    const arith::SinCos p = arith::glibc_sincosf(theta);
    if (arith::float_to_bits(s) == arith::float_to_bits(p.sin) &&
        arith::float_to_bits(c) == arith::float_to_bits(p.cos))
      return;
    if (mismatches++ == 0) {
      std::ostringstream os;
      os.precision(9);
      os << "theta " << theta << " (bits " << std::hex << arith::float_to_bits(theta) << std::dec
         << "): glibc sin " << s << " cos " << c << ", port sin " << p.sin << " cos " << p.cos;
      first = os.str();
    }
  }
  std::string report() const {
    return mismatches == 0 ? std::string() : std::to_string(mismatches) + " mismatches; first: " + first;
  }
};

// The largest radian value of a keypoint angle: fl(nextbelow(360) * FPI), just below 2*pi.
const float kMaxTheta = arith::degrees_to_radians(std::nextafter(360.f, 0.f));

float next_up(float v) { return std::nextafter(v, std::numeric_limits<float>::infinity()); }
float next_down(float v) { return std::nextafter(v, -std::numeric_limits<float>::infinity()); }

// Every 8th binary32 angle of [0, 360), converted to radians as ORB-SLAM3 does.
TEST(GlibcSinCos, EveryEighthKeypointAngle) {
  SinCosCheck check;
  const std::uint32_t end = arith::float_to_bits(360.f);
  for (std::uint32_t bits = 0; bits < end; bits += 8)
    check(arith::degrees_to_radians(arith::bits_to_float(bits)));
  EXPECT_EQ(check.report(), "");
  EXPECT_GT(check.checked, 140000000);
  EXPECT_LT(kMaxTheta, static_cast<float>(2 * M_PI));
}

TEST(GlibcSinCos, RandomAngles) {
  Rng rng(61);
  SinCosCheck check;
  for (int i = 0; i < 2000000; ++i) check(arith::degrees_to_radians(uniform_float(rng, 0.f, 360.f)));
  for (int i = 0; i < 1000000; ++i) check(uniform_float(rng, 0.f, kMaxTheta));
  EXPECT_EQ(check.report(), "");
}

TEST(GlibcSinCos, TinyArguments) {
  SinCosCheck check;
  const float limit = std::ldexp(1.f, -12);
  check(0.f);
  check(std::numeric_limits<float>::denorm_min());
  check(std::numeric_limits<float>::min());
  for (float v = limit; v > 1e-30f; v = v * 0.75f) {
    check(v);
    check(next_down(v));
  }
  float up = limit, down = limit;
  for (int k = 0; k < 4096; ++k, up = next_up(up), down = next_down(down)) {
    check(up);
    check(down);
  }
  EXPECT_EQ(check.report(), "");
}

TEST(GlibcSinCos, NearReductionAndQuadrantBoundaries) {
  SinCosCheck check;
  auto around = [&](float centre) {
    float up = centre, down = centre;
    for (int k = 0; k < 2048; ++k, up = next_up(up), down = next_down(down)) {
      if (up <= kMaxTheta) check(up);
      if (down >= 0.f) check(down);
    }
  };
  around(0.75f);                              // where glibc starts reducing
  around(static_cast<float>(M_PI / 4));       // the boundary a reader would expect
  for (int k = 1; k <= 4; ++k) around(static_cast<float>(k * M_PI / 2));
  around(kMaxTheta);
  // Angles of whole degrees and their neighbours, in radians as the pipeline makes them.
  for (int deg = 0; deg < 360; ++deg) around(arith::degrees_to_radians(static_cast<float>(deg)));
  EXPECT_EQ(check.report(), "");
}

}  // namespace
}  // namespace orbgpu::test
