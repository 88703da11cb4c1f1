#pragma once
// libstdc++'s std::sort (introsort.hpp) recast for a thread block: the same result, bit for bit,
// computed level by level over the disjoint ranges of the introsort recursion (algorithm 3.5).
// The block sort itself is src/cuda/kernels/block_sort.hpp; these are the steps it shares.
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

}  // namespace orbgpu::arith
