#pragma once
// libstdc++'s std::sort on a thread block, bit for bit (arith/introsort_parallel.hpp explains
// why): the ranges of one introsort recursion level at once, a warp per range, then a stable
// rank sort in place of the final insertion sort.
#include "../exec/execution.hpp"
#include "orbgpu/arith/introsort_parallel.hpp"

namespace orbgpu::cuda::kernels {

inline constexpr int kMaxSortRanges = 256;

struct BlockSortShared {
  arith::SortRange ranges[2][kMaxSortRanges];
  int n_ranges[2];
};

// Partitions one range with a warp; returns the cut (uniform). `left`/`right`: scratch for the
// range's stopper positions.
template <class Warp, class T, class Less>
ORBGPU_KERNEL int warp_partition(const Warp& w, T* a, const arith::SortRange& r, int* left, int* right, Less less) {
  namespace d = arith::introsort_detail;
  w.each([&](int lane) {
    if (lane == 0) d::median_to_front(a + r.lo, a + r.lo + 1, a + r.lo + (r.hi - r.lo) / 2, a + r.hi - 1, less);
  });
  const T pivot = a[r.lo];
  exec::Local<Warp, int> stop(w);
  int n_left = 0, n_right = 0;
  for (int p0 = r.lo + 1; p0 < r.hi; p0 += exec::kWarpSize) {
    w.each([&](int lane) { stop[lane] = p0 + lane < r.hi && !less(a[p0 + lane], pivot); });
    const unsigned m = w.ballot(stop);
    w.each([&](int lane) {
      if (stop[lane]) left[n_left + exec::popcount(m & exec::lanes_below(lane))] = p0 + lane;
    });
    n_left += exec::popcount(m);
  }
  for (int q0 = r.hi - 1; q0 > r.lo; q0 -= exec::kWarpSize) {
    w.each([&](int lane) { stop[lane] = q0 - lane > r.lo && !less(pivot, a[q0 - lane]); });
    const unsigned m = w.ballot(stop);
    w.each([&](int lane) {
      if (stop[lane]) right[n_right + exec::popcount(m & exec::lanes_below(lane))] = q0 - lane;
    });
    n_right += exec::popcount(m);
  }
  const int pairs = n_left < n_right ? n_left : n_right;
  int swaps = pairs;
  for (int k0 = 0; k0 < pairs; k0 += exec::kWarpSize) {
    w.each([&](int lane) { stop[lane] = k0 + lane < pairs && !(left[k0 + lane] < right[k0 + lane]); });
    const unsigned m = w.ballot(stop);
    if (m) {
      swaps = k0 + exec::first_set(m) - 1;
      break;
    }
  }
  w.each([&](int lane) {
    for (int k = lane; k < swaps; k += exec::kWarpSize) d::swap_values(a[left[k]], a[right[k]]);
  });
  return arith::partition_cut(left, n_left, right, swaps);
}

// Sorts a[0..n) exactly as arith::libstdcxx_sort. scratch: 2n ints; out: n elements.
template <class Block, class T, class Less>
ORBGPU_KERNEL void block_libstdcxx_sort(const Block& b, BlockSortShared& s, T* a, int n, int* scratch, T* out,
                                        Less less) {
  namespace d = arith::introsort_detail;
  if (n <= 1) return;
  exec::first_thread(b, [&] {
    s.ranges[0][0] = arith::SortRange{0, n, 2 * d::floor_log2(n)};
    s.n_ranges[0] = n > d::kThreshold ? 1 : 0;
    s.n_ranges[1] = 0;
  });
  int cur = 0;
  while (s.n_ranges[cur] > 0) {
    const int count = s.n_ranges[cur];
    b.each_warp([&](const auto& w) {
      for (int i = w.index(); i < count; i += b.warps()) {
        const arith::SortRange r = s.ranges[cur][i];
        if (r.depth == 0) {
          w.each([&](int lane) {
            if (lane == 0) d::heap_sort(a + r.lo, a + r.hi, less);
          });
          continue;
        }
        const int cut = warp_partition(w, a, r, scratch + r.lo, scratch + n + r.lo, less);
        w.each([&](int lane) {
          if (lane != 0) return;
          for (const arith::SortRange child : {arith::SortRange{cut, r.hi, r.depth - 1},
                                               arith::SortRange{r.lo, cut, r.depth - 1}}) {
            if (child.hi - child.lo <= d::kThreshold) continue;
            const int slot = exec::atomic_add(&s.n_ranges[1 - cur], 1);
            if (slot < kMaxSortRanges)
              s.ranges[1 - cur][slot] = child;
            else  // more ranges than the table holds: this one runs sequentially, same result
              arith::introsort_loop(a, child.lo, child.hi, child.depth, less);
          }
        });
      }
    });
    exec::first_thread(b, [&] {
      s.n_ranges[cur] = 0;
      if (s.n_ranges[1 - cur] > kMaxSortRanges) s.n_ranges[1 - cur] = kMaxSortRanges;
    });
    cur = 1 - cur;
  }
  exec::for_each_index(b, n, [&](int i) { out[arith::stable_rank(a, n, i, less)] = a[i]; });
  exec::for_each_index(b, n, [&](int i) { a[i] = out[i]; });
}

}  // namespace orbgpu::cuda::kernels
