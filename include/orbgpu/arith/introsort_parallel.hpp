#pragma once
// libstdc++'s std::sort (introsort.hpp) recast for a thread block: the same result, bit for bit,
// computed level by level over the disjoint ranges of the introsort recursion (algorithm 3.5).
//
// Why this equals the sequential sort:
// * The ranges of one recursion level are disjoint, so they can be partitioned at once.
// * unguarded_partition(f, l, p) swaps the k-th element from the left that is not less than
//   the pivot with the k-th element from the right that the pivot is not less than, while the
//   first lies left of the second. With L (ascending) and R (descending) those positions in the
//   range as it was before the partition, the swaps are k < K for the first K with
//   !(L[K] < R[K]), and the cut is min(L[K], R[K-1]): the scans only meet elements that no
//   earlier swap has moved, except the one just swapped, where they stop.
// * The final insertion sort moves no element past an equal one: it is a stable sort of the
//   array the recursion leaves, so any stable sort (here, by rank) gives the same result.
// * A range that reaches the depth limit is heapsorted as the reference does (rare).
#include <vector>

#include "orbgpu/arith/introsort.hpp"

namespace orbgpu::arith {

struct SortRange {
  int lo, hi, depth;
};

// The swap count K of a partition from its stopper lists (L ascending, R descending).
ORBGPU_HD inline int partition_swap_count(const int* left, int n_left, const int* right, int n_right) {
  const int n = n_left < n_right ? n_left : n_right;
  for (int k = 0; k < n; ++k)
    if (!(left[k] < right[k])) return k;
  return n;
}

// The cut the partition returns, given K; -1 if the lists cannot describe the scan (a bug).
ORBGPU_HD inline int partition_cut(const int* left, int n_left, const int* right, int swaps) {
  const int no_position = 0x7fffffff;
  const int l = swaps < n_left ? left[swaps] : no_position;
  const int r = swaps > 0 ? right[swaps - 1] : no_position;
  const int cut = l < r ? l : r;
  return cut == no_position ? -1 : cut;
}

// The stable rank of a[i] in a[0..n).
template <class T, class Less>
ORBGPU_HD inline int stable_rank(const T* a, int n, int i, Less less) {
  int rank = 0;
  for (int j = 0; j < n; ++j)
    if (less(a[j], a[i]) || (j < i && !less(a[i], a[j]))) ++rank;
  return rank;
}

// Host twin of the block sort in the CUDA quadtree kernel. `scratch`: 2n ints; `out`: n items.
// Leaves the sorted sequence in a[0..n).
template <class T, class Less>
inline void libstdcxx_sort_by_levels(T* a, int n, Less less, int* scratch, T* out) {
  namespace d = introsort_detail;
  if (n <= 1) return;
  int* left = scratch;
  int* right = scratch + n;
  std::vector<SortRange> pending{SortRange{0, n, 2 * d::floor_log2(n)}};
  while (!pending.empty()) {
    std::vector<SortRange> deeper;
    for (const SortRange r : pending) {
      if (r.hi - r.lo <= d::kThreshold) continue;
      if (r.depth == 0) {
        d::heap_sort(a + r.lo, a + r.hi, less);
        continue;
      }
      T* lo = a + r.lo;
      d::median_to_front(lo, lo + 1, lo + (r.hi - r.lo) / 2, a + r.hi - 1, less);
      const T pivot = *lo;
      int n_left = 0, n_right = 0;
      for (int p = r.lo + 1; p < r.hi; ++p)
        if (!less(a[p], pivot)) left[r.lo + n_left++] = p;
      for (int q = r.hi - 1; q > r.lo; --q)
        if (!less(pivot, a[q])) right[r.lo + n_right++] = q;
      const int swaps = partition_swap_count(left + r.lo, n_left, right + r.lo, n_right);
      const int cut = partition_cut(left + r.lo, n_left, right + r.lo, swaps);
      for (int k = 0; k < swaps; ++k) d::swap_values(a[left[r.lo + k]], a[right[r.lo + k]]);
      deeper.push_back(SortRange{cut, r.hi, r.depth - 1});
      deeper.push_back(SortRange{r.lo, cut, r.depth - 1});
    }
    pending.swap(deeper);
  }
  for (int i = 0; i < n; ++i) out[stable_rank(a, n, i, less)] = a[i];
  for (int i = 0; i < n; ++i) a[i] = out[i];
}

}  // namespace orbgpu::arith
