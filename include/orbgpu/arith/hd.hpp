#pragma once
// Host/device qualifiers and correctly rounded arithmetic shared by the CPU and GPU code.
//
// Every function here rounds each operation separately (IEEE round-to-nearest-even). On the
// device the explicit _rn intrinsics stop nvcc from contracting a*b+c into an FMA; on the host
// the project compiles with -ffp-contract=off for the same reason (algorithm 5.1).
#include <cmath>
#include <cstdint>

#if defined(__CUDACC__)
#define ORBGPU_HD __host__ __device__
#else
#define ORBGPU_HD
#endif

namespace orbgpu::arith {

ORBGPU_HD inline float fmul(float a, float b) {
#if defined(__CUDA_ARCH__)
  return __fmul_rn(a, b);
#else
  return a * b;
#endif
}
ORBGPU_HD inline float fadd(float a, float b) {
#if defined(__CUDA_ARCH__)
  return __fadd_rn(a, b);
#else
  return a + b;
#endif
}
ORBGPU_HD inline float fsub(float a, float b) {
#if defined(__CUDA_ARCH__)
  return __fsub_rn(a, b);
#else
  return a - b;
#endif
}
ORBGPU_HD inline float fdiv(float a, float b) {
#if defined(__CUDA_ARCH__)
  return __fdiv_rn(a, b);
#else
  return a / b;
#endif
}
ORBGPU_HD inline float ffma(float a, float b, float c) {
#if defined(__CUDA_ARCH__)
  return __fmaf_rn(a, b, c);
#else
  return std::fma(a, b, c);
#endif
}
ORBGPU_HD inline double dmul(double a, double b) {
#if defined(__CUDA_ARCH__)
  return __dmul_rn(a, b);
#else
  return a * b;
#endif
}
ORBGPU_HD inline double dadd(double a, double b) {
#if defined(__CUDA_ARCH__)
  return __dadd_rn(a, b);
#else
  return a + b;
#endif
}
ORBGPU_HD inline double dsub(double a, double b) {
#if defined(__CUDA_ARCH__)
  return __dsub_rn(a, b);
#else
  return a - b;
#endif
}

// Round to nearest, ties to even: cvRound / cvtss2si under the default MXCSR.
ORBGPU_HD inline int round_even(float v) {
#if defined(__CUDA_ARCH__)
  return __float2int_rn(v);
#else
  return static_cast<int>(std::lrint(v));
#endif
}
ORBGPU_HD inline int round_even(double v) {
#if defined(__CUDA_ARCH__)
  return __double2int_rn(v);
#else
  return static_cast<int>(std::lrint(v));
#endif
}

ORBGPU_HD inline float bits_to_float(std::uint32_t bits) {
#if defined(__CUDA_ARCH__)
  return __uint_as_float(bits);
#else
  float f;
  __builtin_memcpy(&f, &bits, sizeof f);
  return f;
#endif
}
ORBGPU_HD inline std::uint32_t float_to_bits(float f) {
#if defined(__CUDA_ARCH__)
  return __float_as_uint(f);
#else
  std::uint32_t bits;
  __builtin_memcpy(&bits, &f, sizeof f);
  return bits;
#endif
}

ORBGPU_HD inline int imin(int a, int b) { return a < b ? a : b; }
ORBGPU_HD inline int imax(int a, int b) { return a > b ? a : b; }
ORBGPU_HD inline int iclamp(int v, int lo, int hi) { return v < lo ? lo : (v > hi ? hi : v); }

}  // namespace orbgpu::arith
