#pragma once
// libstdc++'s std::sort on a thread block, bit for bit (arith/introsort_parallel.hpp; its host
// twin there is libstdcxx_sort_by_levels). Device code only.
#include "orbgpu/arith/introsort_parallel.hpp"

namespace orbgpu::cuda {

inline constexpr unsigned kSortFullMask = 0xffffffffu;
inline constexpr int kMaxSortRanges = 256;

// Partitions one range of libstdc++'s introsort with a warp (arith/introsort_parallel.hpp);
// returns the cut to every lane. `left`/`right`: scratch for the range's stopper positions.
template <class T, class Less>
__device__ int warp_partition(T* a, const arith::SortRange& r, int* left, int* right, Less less) {
  namespace d = arith::introsort_detail;
  const int lane = threadIdx.x & 31;
  if (lane == 0) d::median_to_front(a + r.lo, a + r.lo + 1, a + r.lo + (r.hi - r.lo) / 2, a + r.hi - 1, less);
  __syncwarp();
  const T pivot = a[r.lo];
  const unsigned below = (1u << lane) - 1u;
  int n_left = 0, n_right = 0;
  for (int p0 = r.lo + 1; p0 < r.hi; p0 += 32) {
    const int p = p0 + lane;
    const bool stop = p < r.hi && !less(a[p], pivot);
    const unsigned m = __ballot_sync(kSortFullMask, stop);
    if (stop) left[n_left + __popc(m & below)] = p;
    n_left += __popc(m);
  }
  for (int q0 = r.hi - 1; q0 > r.lo; q0 -= 32) {
    const int q = q0 - lane;
    const bool stop = q > r.lo && !less(pivot, a[q]);
    const unsigned m = __ballot_sync(kSortFullMask, stop);
    if (stop) right[n_right + __popc(m & below)] = q;
    n_right += __popc(m);
  }
  __syncwarp();
  const int pairs = n_left < n_right ? n_left : n_right;
  int swaps = pairs;
  for (int k0 = 0; k0 < pairs; k0 += 32) {
    const int k = k0 + lane;
    const unsigned m = __ballot_sync(kSortFullMask, k < pairs && !(left[k] < right[k]));
    if (m) {
      swaps = k0 + __ffs(m) - 1;
      break;
    }
  }
  for (int k = lane; k < swaps; k += 32) d::swap_values(a[left[k]], a[right[k]]);
  const int cut = arith::partition_cut(left, n_left, right, swaps);
  __syncwarp();
  return cut;
}

// Sorts a[0..n) exactly as arith::libstdcxx_sort with the whole block: the introsort ranges of
// one recursion level at once, a warp per range, then a stable rank sort for the final
// insertion sort. scratch: 2n ints; out: n elements.
template <class T, class Less>
__device__ void block_libstdcxx_sort(T* a, int n, int* scratch, T* out, Less less) {
  namespace d = arith::introsort_detail;
  __shared__ arith::SortRange ranges[2][kMaxSortRanges];
  __shared__ int n_ranges[2];
  if (n <= 1) return;
  const int tid = threadIdx.x, warp = tid / 32, lane = tid & 31, warps = blockDim.x / 32;
  if (tid == 0) {
    ranges[0][0] = arith::SortRange{0, n, 2 * d::floor_log2(n)};
    n_ranges[0] = n > d::kThreshold ? 1 : 0;
    n_ranges[1] = 0;
  }
  __syncthreads();
  int cur = 0;
  while (n_ranges[cur] > 0) {
    const int count = n_ranges[cur];
    for (int i = warp; i < count; i += warps) {
      const arith::SortRange r = ranges[cur][i];
      if (r.depth == 0) {
        if (lane == 0) d::heap_sort(a + r.lo, a + r.hi, less);
        __syncwarp();
        continue;
      }
      const int cut = warp_partition(a, r, scratch + r.lo, scratch + n + r.lo, less);
      if (lane == 0) {
        for (const arith::SortRange child : {arith::SortRange{cut, r.hi, r.depth - 1},
                                             arith::SortRange{r.lo, cut, r.depth - 1}}) {
          if (child.hi - child.lo <= d::kThreshold) continue;
          const int slot = atomicAdd(&n_ranges[1 - cur], 1);
          if (slot < kMaxSortRanges)
            ranges[1 - cur][slot] = child;
          else  // more ranges than the table holds: this one runs sequentially, same result
            arith::introsort_loop(a, child.lo, child.hi, child.depth, less);
        }
      }
      __syncwarp();
    }
    __syncthreads();
    if (tid == 0) {
      n_ranges[cur] = 0;
      if (n_ranges[1 - cur] > kMaxSortRanges) n_ranges[1 - cur] = kMaxSortRanges;
    }
    cur = 1 - cur;
    __syncthreads();
  }
  for (int i = tid; i < n; i += blockDim.x) out[arith::stable_rank(a, n, i, less)] = a[i];
  __syncthreads();
  for (int i = tid; i < n; i += blockDim.x) a[i] = out[i];
  __syncthreads();
}

}  // namespace orbgpu::cuda
