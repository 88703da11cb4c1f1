#pragma once
// glibc 2.36's binary32 sincosf for 0 <= y < 2*pi (algorithm appendix A: the radians of a keypoint
// angle in [0, 360)), in binary64 arithmetic with every operation separately rounded, so host and
// device reproduce glibc's values exactly. Beyond 2*pi glibc's FMA build fuses the range
// reduction and the two can differ in the last place; the extractor never goes there.
#include <cstdint>

#include "orbgpu/arith/hd.hpp"

namespace orbgpu::arith {

struct SinCos {
  float sin, cos;
};

ORBGPU_HD inline SinCos glibc_sincosf(float y) {
  const double s1 = -0x1.555545995a603p-3, s2 = 0x1.1107605230bc4p-7, s3 = -0x1.994eb3774cf24p-13;
  double c0 = 1.0, c1 = -0x1.ffffffd0c621cp-2, c2 = 0x1.55553e1068f19p-5;
  double c3 = -0x1.6c087e89a359dp-10, c4 = 0x1.99343027bf8c3p-16;
  const double inv_half_pi = 0x1.45F306DC9C883p+23;  // 2/pi * 2^24
  const double half_pi = 0x1.921FB54442D18p0;

  const std::uint32_t top12 = (float_to_bits(y) >> 20) & 0x7ffu;
  if (top12 < 0x398u) return SinCos{y, 1.0f};  // |y| < 2^-12

  double x = static_cast<double>(y);
  int n = 0;
  bool negate = false;
  if (top12 >= 0x3f4u) {  // |y| >= 0.75 (glibc compares the top bits with those of pi/4)
    const double r = dmul(x, inv_half_pi);
    n = (static_cast<std::int32_t>(r) + 0x800000) >> 24;
    x = dsub(x, dmul(static_cast<double>(n), half_pi));
    negate = (n & 3) == 1 || (n & 3) == 2;
    if (n & 2) {
      c0 = -c0;
      c1 = -c1;
      c2 = -c2;
      c3 = -c3;
      c4 = -c4;
    }
  }
  const double xs = negate ? -x : x;
  const double x2 = dmul(x, x);
  const double x3 = dmul(x2, xs);
  const double x4 = dmul(x2, x2);
  const double ps = dadd(s2, dmul(x2, s3));
  const double pc = dadd(c3, dmul(x2, c4));
  const double cc1 = dadd(c0, dmul(x2, c1));
  const double x5 = dmul(x3, x2);
  const double x6 = dmul(x4, x2);
  double vs = dadd(xs, dmul(x3, s1));
  double vc = dadd(cc1, dmul(x4, c2));
  vs = dadd(vs, dmul(x5, ps));
  vc = dadd(vc, dmul(x6, pc));
  const float fs = static_cast<float>(vs);
  const float fc = static_cast<float>(vc);
  if (n & 1) return SinCos{fc, fs};
  return SinCos{fs, fc};
}

}  // namespace orbgpu::arith
