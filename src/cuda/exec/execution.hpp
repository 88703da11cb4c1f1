#pragma once
// The execution model the kernels are written in (docs/kernels.md). A kernel body is a function
// template of an executor: a Block (all threads of one CUDA block) or a Warp (32 lanes). It runs
// in phases: `each(f)` calls f(thread) for every thread and ends with a barrier. Outside phases
// the body's control flow and plain variables are uniform (the same in every thread); what
// differs per thread lives in Local<Exec, T>, shared memory is a struct the kernel passes in,
// and collectives (scan, vote, shuffle) take Locals and return uniform values.
//
// device_executor.cuh runs a body as a CUDA kernel; host_executor.hpp runs the same body on the
// CPU, thread by thread, so the kernels' own logic is tested where there is no GPU.
#include <cstdint>

#include "orbgpu/arith/hd.hpp"

#if defined(__CUDACC__)
#define ORBGPU_KERNEL __device__
#else
#define ORBGPU_KERNEL
#endif

namespace orbgpu::cuda::exec {

inline constexpr int kWarpSize = 32;

// blockIdx (or gridDim) as ints.
struct Index3 {
  int x, y, z;
};

// A grid and its block size (blocks are one-dimensional, a multiple of kWarpSize).
struct LaunchShape {
  Index3 grid;
  int threads;
  int blocks() const { return grid.x * grid.y * grid.z; }
};

template <class Exec, class T>
using Local = typename Exec::template Local<T>;

ORBGPU_HD inline int popcount(unsigned v) {
#if defined(__CUDA_ARCH__)
  return __popc(v);
#else
  return __builtin_popcount(v);
#endif
}
// 1 + the index of the lowest set bit, 0 for none (CUDA's __ffs).
ORBGPU_HD inline int first_set(unsigned v) {
#if defined(__CUDA_ARCH__)
  return __ffs(static_cast<int>(v));
#else
  return __builtin_ffs(static_cast<int>(v));
#endif
}
ORBGPU_HD inline unsigned lanes_below(int lane) { return (1u << lane) - 1u; }

// Atomics on global or shared memory; the host executor runs one thread at a time, so plain
// read-modify-write is atomic there.
ORBGPU_HD inline int atomic_add(int* p, int v) {
#if defined(__CUDA_ARCH__)
  return atomicAdd(p, v);
#else
  const int old = *p;
  *p += v;
  return old;
#endif
}
ORBGPU_HD inline int atomic_exch(int* p, int v) {
#if defined(__CUDA_ARCH__)
  return atomicExch(p, v);
#else
  const int old = *p;
  *p = v;
  return old;
#endif
}
ORBGPU_HD inline unsigned long long atomic_max(unsigned long long* p, unsigned long long v) {
#if defined(__CUDA_ARCH__)
  return atomicMax(p, v);
#else
  const unsigned long long old = *p;
  if (v > old) *p = v;
  return old;
#endif
}

// f(i) for i in [0, count), spread over the executor's threads (a grid-stride loop).
template <class Exec, class F>
ORBGPU_KERNEL void for_each_index(const Exec& ex, int count, F f) {
  const int n = ex.size();
  ex.each([&](int t) {
    for (int i = t; i < count; i += n) f(i);
  });
}

// The thread that runs single-thread steps of a phase.
template <class Exec, class F>
ORBGPU_KERNEL void first_thread(const Exec& ex, F f) {
  ex.each([&](int t) {
    if (t == 0) f();
  });
}

// Exclusive prefix sum of value(i) over i < count in chunks of the block, calling emit(i, offset)
// for each i; returns the total (uniform).
template <class Block, class Value, class Emit>
ORBGPU_KERNEL int scan_emit(const Block& b, int count, Value value, Emit emit) {
  Local<Block, int> v(b), offset(b);
  int base = 0;
  for (int c0 = 0; c0 < count; c0 += b.size()) {
    b.each([&](int t) { v[t] = c0 + t < count ? value(c0 + t) : 0; });
    const int total = b.exclusive_sum(v, offset);
    b.each([&](int t) {
      if (c0 + t < count) emit(c0 + t, base + offset[t]);
    });
    base += total;
  }
  return base;
}

}  // namespace orbgpu::cuda::exec
