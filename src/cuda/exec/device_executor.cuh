#pragma once
// Runs kernel bodies (execution.hpp) as CUDA code: a thread's Local is one register, a phase is
// the thread's own call followed by __syncthreads (__syncwarp for a warp), and collectives are
// shuffles, votes and a block scan. Device code only; 1-D blocks whose size is a multiple of 32.
#include "execution.hpp"

namespace orbgpu::cuda::exec {

inline constexpr unsigned kFullMask = 0xffffffffu;

template <class T>
class DeviceLocal {
 public:
  template <class Exec>
  __device__ explicit DeviceLocal(const Exec&) : value_{} {}
  __device__ T& operator[](int) { return value_; }
  __device__ const T& operator[](int) const { return value_; }

 private:
  T value_;
};

// __shfl_xor_sync / __shfl_sync of any trivially copyable value, word by word.
template <class T>
__device__ T shuffle_words(const T& v, int lane_or_mask, bool xor_mode) {
  static_assert(sizeof(T) % 4 == 0, "shuffled values are whole 32-bit words");
  unsigned words[sizeof(T) / 4];
  memcpy(words, &v, sizeof(T));
  for (unsigned& w : words)
    w = xor_mode ? __shfl_xor_sync(kFullMask, w, lane_or_mask) : __shfl_sync(kFullMask, w, lane_or_mask);
  T out;
  memcpy(&out, words, sizeof(T));
  return out;
}

class DeviceWarp {
 public:
  template <class T>
  using Local = DeviceLocal<T>;

  __device__ explicit DeviceWarp(int index) : index_(index) {}
  __device__ int index() const { return index_; }
  __device__ int size() const { return kWarpSize; }
  template <class F>
  __device__ void each(F&& f) const {
    f(static_cast<int>(threadIdx.x & (kWarpSize - 1)));
    __syncwarp();
  }
  __device__ unsigned ballot(const Local<int>& flag) const { return __ballot_sync(kFullMask, flag[0] != 0); }
  template <class T, class Op>
  __device__ void butterfly(Local<T>& v, Op op) const {
    for (int off = kWarpSize / 2; off > 0; off >>= 1) v[0] = op(v[0], shuffle_words(v[0], off, true));
  }
  __device__ int sum(Local<int> v) const {
    butterfly(v, [](int a, int b) { return a + b; });
    return v[0];
  }
  template <class T>
  __device__ T shfl(const Local<T>& v, int lane) const {
    return shuffle_words(v[0], lane, false);
  }

 private:
  int index_;
};

class DeviceBlock {
 public:
  template <class T>
  using Local = DeviceLocal<T>;

  __device__ Index3 block_index() const {
    return {static_cast<int>(blockIdx.x), static_cast<int>(blockIdx.y), static_cast<int>(blockIdx.z)};
  }
  __device__ int size() const { return static_cast<int>(blockDim.x); }
  __device__ int warps() const { return size() / kWarpSize; }
  template <class F>
  __device__ void each(F&& f) const {
    f(static_cast<int>(threadIdx.x));
    __syncthreads();
  }
  template <class F>
  __device__ void each_warp(F&& f) const {
    f(DeviceWarp(static_cast<int>(threadIdx.x) / kWarpSize));
    __syncthreads();
  }
  __device__ bool any(const Local<int>& flag) const { return __syncthreads_or(flag[0]) != 0; }
  // Warp scans by shuffle, then a scan of the warp totals by the first warp.
  __device__ int exclusive_sum(const Local<int>& value, Local<int>& offset) const {
    __shared__ int warp_totals[kWarpSize];
    const int lane = static_cast<int>(threadIdx.x) & (kWarpSize - 1);
    const int warp = static_cast<int>(threadIdx.x) / kWarpSize;
    int inclusive = value[0];
    for (int d = 1; d < kWarpSize; d <<= 1) {
      const int other = __shfl_up_sync(kFullMask, inclusive, d);
      if (lane >= d) inclusive += other;
    }
    if (lane == kWarpSize - 1) warp_totals[warp] = inclusive;
    __syncthreads();
    if (warp == 0) {
      int total = lane < warps() ? warp_totals[lane] : 0;
      for (int d = 1; d < kWarpSize; d <<= 1) {
        const int other = __shfl_up_sync(kFullMask, total, d);
        if (lane >= d) total += other;
      }
      if (lane < warps()) warp_totals[lane] = total;
    }
    __syncthreads();
    offset[0] = (warp > 0 ? warp_totals[warp - 1] : 0) + inclusive - value[0];
    const int sum = warp_totals[warps() - 1];
    __syncthreads();  // the totals are reused by the next scan
    return sum;
  }
};

}  // namespace orbgpu::cuda::exec
