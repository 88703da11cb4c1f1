#pragma once
// Runs kernel bodies (execution.hpp) on the CPU: a phase calls every thread in turn, so the end
// of a phase is a barrier by construction, and a warp collective sees all 32 lanes' values.
// ThreadOrder::Reverse runs threads, lanes, warps and blocks backwards: a body whose result
// depends on the order threads run in (a race on the device) gives different output in the
// two orders, which the host kernel tests compare.
#include <type_traits>
#include <vector>

#include "execution.hpp"

namespace orbgpu::cuda::exec {

enum class ThreadOrder { Forward, Reverse };

// One value per thread (or lane).
template <class T>
class HostLocal {
  static_assert(!std::is_same_v<T, bool>, "use int for per-thread flags");

 public:
  template <class Exec>
  explicit HostLocal(const Exec& ex) : values_(static_cast<size_t>(ex.size())) {}
  T& operator[](int t) { return values_[static_cast<size_t>(t)]; }
  const T& operator[](int t) const { return values_[static_cast<size_t>(t)]; }

 private:
  std::vector<T> values_;
};

// Calls f(i) for i in [0, n) in `order`.
template <class F>
void in_order(int n, ThreadOrder order, F&& f) {
  if (order == ThreadOrder::Forward) {
    for (int i = 0; i < n; ++i) f(i);
  } else {
    for (int i = n - 1; i >= 0; --i) f(i);
  }
}

class HostWarp {
 public:
  template <class T>
  using Local = HostLocal<T>;

  HostWarp(int index, ThreadOrder order) : index_(index), order_(order) {}
  int index() const { return index_; }
  int size() const { return kWarpSize; }
  template <class F>
  void each(F&& f) const {
    in_order(kWarpSize, order_, f);
  }
  // __ballot_sync over the whole warp: bit i is lane i's flag.
  unsigned ballot(const Local<int>& flag) const {
    unsigned bits = 0;
    for (int lane = 0; lane < kWarpSize; ++lane)
      if (flag[lane]) bits |= 1u << lane;
    return bits;
  }
  // The xor butterfly (offsets 16, 8, 4, 2, 1): every lane ends with the combination of all,
  // in the device's order of operands.
  template <class T, class Op>
  void butterfly(Local<T>& v, Op op) const {
    for (int off = kWarpSize / 2; off > 0; off >>= 1) {
      std::vector<T> before(kWarpSize);
      for (int lane = 0; lane < kWarpSize; ++lane) before[lane] = v[lane];
      for (int lane = 0; lane < kWarpSize; ++lane) v[lane] = op(before[lane], before[lane ^ off]);
    }
  }
  int sum(Local<int> v) const {
    butterfly(v, [](int a, int b) { return a + b; });
    return v[0];
  }
  // Lane `lane`'s value, to every lane.
  template <class T>
  T shfl(const Local<T>& v, int lane) const {
    return v[lane];
  }

 private:
  int index_;
  ThreadOrder order_;
};

class HostBlock {
 public:
  template <class T>
  using Local = HostLocal<T>;

  HostBlock(Index3 block_index, int threads, ThreadOrder order)
      : index_(block_index), threads_(threads), order_(order) {}
  Index3 block_index() const { return index_; }
  int size() const { return threads_; }
  int warps() const { return threads_ / kWarpSize; }
  template <class F>
  void each(F&& f) const {
    in_order(threads_, order_, f);
  }
  // Each warp runs its whole body before the next starts (warps are independent on the device
  // until the barrier at the end).
  template <class F>
  void each_warp(F&& f) const {
    in_order(warps(), order_, [&](int w) { f(HostWarp(w, order_)); });
  }
  // __syncthreads_or.
  bool any(const Local<int>& flag) const {
    for (int t = 0; t < threads_; ++t)
      if (flag[t]) return true;
    return false;
  }
  // offset[t] = the sum of value[u] for u < t; returns the sum of all.
  int exclusive_sum(const Local<int>& value, Local<int>& offset) const {
    int sum = 0;
    for (int t = 0; t < threads_; ++t) {
      offset[t] = sum;
      sum += value[t];
    }
    return sum;
  }

 private:
  Index3 index_;
  int threads_;
  ThreadOrder order_;
};

// Runs body(block) for every block of `shape` (none for an empty grid).
template <class Body>
void run_blocks(const LaunchShape& shape, ThreadOrder order, Body&& body) {
  const Index3 g = shape.grid;
  in_order(shape.blocks(), order, [&](int i) {
    const Index3 index{i % g.x, (i / g.x) % g.y, i / (g.x * g.y)};
    body(HostBlock(index, shape.threads, order));
  });
}

}  // namespace orbgpu::cuda::exec
