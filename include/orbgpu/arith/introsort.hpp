#pragma once
// A replica of libstdc++'s std::sort (introsort + final insertion sort, GCC 12), algorithm 3.5.
//
// ORB-SLAM3 sorts quadtree nodes with std::sort on keys that tie often; the unstable order it
// leaves among equal keys decides which nodes are split, so any other sort changes the output.
// The recursion of __introsort_loop is replaced by an explicit stack: the sub-ranges it visits
// are disjoint, so the order in which they are processed does not change the result.
#include "orbgpu/arith/hd.hpp"

namespace orbgpu::arith {

namespace introsort_detail {

inline constexpr int kThreshold = 16;

template <class T>
ORBGPU_HD inline void swap_values(T& a, T& b) {
  T t = a;
  a = b;
  b = t;
}

template <class T, class Less>
ORBGPU_HD inline void median_to_front(T* result, T* a, T* b, T* c, Less less) {
  if (less(*a, *b)) {
    if (less(*b, *c)) swap_values(*result, *b);
    else if (less(*a, *c)) swap_values(*result, *c);
    else swap_values(*result, *a);
  } else if (less(*a, *c)) {
    swap_values(*result, *a);
  } else if (less(*b, *c)) {
    swap_values(*result, *c);
  } else {
    swap_values(*result, *b);
  }
}

template <class T, class Less>
ORBGPU_HD inline T* unguarded_partition(T* first, T* last, T* pivot, Less less) {
  while (true) {
    while (less(*first, *pivot)) ++first;
    --last;
    while (less(*pivot, *last)) --last;
    if (!(first < last)) return first;
    swap_values(*first, *last);
    ++first;
  }
}

template <class T, class Less>
ORBGPU_HD inline void adjust_heap(T* first, int hole, int len, T value, Less less) {
  const int top = hole;
  int child = hole;
  while (child < (len - 1) / 2) {
    child = 2 * (child + 1);
    if (less(first[child], first[child - 1])) --child;
    first[hole] = first[child];
    hole = child;
  }
  if ((len & 1) == 0 && child == (len - 2) / 2) {
    child = 2 * (child + 1);
    first[hole] = first[child - 1];
    hole = child - 1;
  }
  int parent = (hole - 1) / 2;
  while (hole > top && less(first[parent], value)) {
    first[hole] = first[parent];
    hole = parent;
    parent = (hole - 1) / 2;
  }
  first[hole] = value;
}

template <class T, class Less>
ORBGPU_HD inline void heap_sort(T* first, T* last, Less less) {
  int len = static_cast<int>(last - first);
  if (len >= 2) {
    for (int parent = (len - 2) / 2;; --parent) {
      adjust_heap(first, parent, len, first[parent], less);
      if (parent == 0) break;
    }
  }
  while (len > 1) {
    --len;
    T value = first[len];
    first[len] = first[0];
    adjust_heap(first, 0, len, value, less);
  }
}

template <class T, class Less>
ORBGPU_HD inline void unguarded_linear_insert(T* last, Less less) {
  T value = *last;
  T* next = last - 1;
  while (less(value, *next)) {
    *last = *next;
    last = next;
    --next;
  }
  *last = value;
}

template <class T, class Less>
ORBGPU_HD inline void insertion_sort(T* first, T* last, Less less) {
  if (first == last) return;
  for (T* i = first + 1; i != last; ++i) {
    if (less(*i, *first)) {
      T value = *i;
      for (T* j = i; j != first; --j) *j = *(j - 1);
      *first = value;
    } else {
      unguarded_linear_insert(i, less);
    }
  }
}

ORBGPU_HD inline int floor_log2(int n) {
  int k = 0;
  while (n > 1) {
    n >>= 1;
    ++k;
  }
  return k;
}

}  // namespace introsort_detail

// __introsort_loop on [lo, hi) of `first` with depth budget `depth` (no final insertion sort).
template <class T, class Less>
ORBGPU_HD inline void introsort_loop(T* first, int lo, int hi, int depth, Less less) {
  namespace d = introsort_detail;
  struct Range {
    int lo, hi, depth;
  };
  // Each pushed range is at most half of its parent's remaining length plus the right part;
  // the depth limit bounds the stack by 2*log2(n) + 2 entries.
  Range stack[2 * 32 + 4];
  int top = 0;
  stack[top++] = Range{lo, hi, depth};
  while (top > 0) {
    Range r = stack[--top];
    while (r.hi - r.lo > d::kThreshold) {
      if (r.depth == 0) {
        d::heap_sort(first + r.lo, first + r.hi, less);
        break;
      }
      --r.depth;
      T* lo = first + r.lo;
      T* hi = first + r.hi;
      T* mid = lo + (hi - lo) / 2;
      d::median_to_front(lo, lo + 1, mid, hi - 1, less);
      const int cut = static_cast<int>(d::unguarded_partition(lo + 1, hi, lo, less) - first);
      stack[top++] = Range{cut, r.hi, r.depth};
      r.hi = cut;
    }
  }
}

// Sorts [first, first + n) exactly as libstdc++'s std::sort(first, first + n, less) does.
template <class T, class Less>
ORBGPU_HD inline void libstdcxx_sort(T* first, int n, Less less) {
  namespace d = introsort_detail;
  if (n <= 1) return;
  introsort_loop(first, 0, n, 2 * d::floor_log2(n), less);
  if (n > d::kThreshold) {
    d::insertion_sort(first, first + d::kThreshold, less);
    for (T* i = first + d::kThreshold; i != first + n; ++i) d::unguarded_linear_insert(i, less);
  } else {
    d::insertion_sort(first, first + n, less);
  }
}

}  // namespace orbgpu::arith
