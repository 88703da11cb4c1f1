// arith::libstdcxx_sort against std::sort of this machine's libstdc++ (GCC 12), including the
// order it leaves among equal keys, and the heapsort fallback of its introsort (algorithm 3.5).
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <utility>
#include <vector>

#include "orbgpu/arith/introsort.hpp"
#include "cuda/exec/host_executor.hpp"
#include "cuda/kernels/block_sort.hpp"
#include "orbgpu/arith/introsort_parallel.hpp"
#include "stages/stage_test_support.hpp"

namespace orbgpu::test {
namespace {

// Sorted by (count, x0) like the quadtree's expansion list; id tells equal keys apart.
struct Item {
  int count, x0;
  int id;
  bool operator==(const Item& o) const { return count == o.count && x0 == o.x0 && id == o.id; }
};

using Comparison = std::pair<int, int>;  // ids of the (left, right) operands

// The key-only order; optionally logs every comparison so whole call sequences can be compared.
struct KeyLess {
  std::vector<Comparison>* log = nullptr;
  bool operator()(const Item& a, const Item& b) const {
    if (log) log->emplace_back(a.id, b.id);
    return a.count < b.count || (a.count == b.count && a.x0 < b.x0);
  }
};

std::vector<Item> random_items(Rng& rng, int n) {
  // From "all equal" to "all distinct", with x0 sometimes constant.
  const int counts = uniform_int(rng, 1, uniform_int(rng, 0, 1) ? 4 : std::max(1, n));
  const int x0s = uniform_int(rng, 0, 2) == 0 ? 1 : uniform_int(rng, 1, 6);
  std::vector<Item> items(n);
  for (int i = 0; i < n; ++i) items[i] = {uniform_int(rng, 1, counts), uniform_int(rng, 0, x0s - 1), i};
  return items;
}

std::vector<Item> std_sorted(std::vector<Item> items, std::vector<Comparison>* log = nullptr) {
  std::sort(items.begin(), items.end(), KeyLess{log});
  return items;
}

std::vector<Item> port_sorted(std::vector<Item> items) {
  arith::libstdcxx_sort(items.data(), static_cast<int>(items.size()), KeyLess{});
  return items;
}

// libstdc++'s std::sort written out recursively as bits/stl_algo.h has it, with the same
// comparison operand order, and counting how often the depth limit switches to heapsort.
class IntrosortModel {
 public:
  IntrosortModel(std::vector<Item>& a, std::vector<Comparison>* log) : a_(a), less_{log} {}

  void sort() {
    const int n = static_cast<int>(a_.size());
    if (n == 0) return;
    int lg = 0;
    while ((2 << lg) <= n) ++lg;
    loop(0, n, 2 * lg);
    if (n > 16) {
      insertion(0, 16);
      for (int i = 16; i < n; ++i) linear_insert(i);
    } else {
      insertion(0, n);
    }
  }
  int heapsorts() const { return heapsorts_; }

 private:
  bool less(int i, int j) const { return less_(a_[i], a_[j]); }

  void loop(int lo, int hi, int depth) {
    while (hi - lo > 16) {
      if (depth == 0) {
        ++heapsorts_;
        heapsort(lo, hi);
        return;
      }
      --depth;
      median_to_front(lo, lo + 1, lo + (hi - lo) / 2, hi - 1);
      const int cut = partition(lo + 1, hi, lo);
      loop(cut, hi, depth);
      hi = cut;
    }
  }
  void median_to_front(int r, int a, int b, int c) {
    if (less(a, b)) {
      if (less(b, c)) std::swap(a_[r], a_[b]);
      else if (less(a, c)) std::swap(a_[r], a_[c]);
      else std::swap(a_[r], a_[a]);
    } else if (less(a, c)) {
      std::swap(a_[r], a_[a]);
    } else if (less(b, c)) {
      std::swap(a_[r], a_[c]);
    } else {
      std::swap(a_[r], a_[b]);
    }
  }
  int partition(int f, int l, int p) {
    while (true) {
      while (less(f, p)) ++f;
      --l;
      while (less(p, l)) --l;
      if (!(f < l)) return f;
      std::swap(a_[f], a_[l]);
      ++f;
    }
  }
  void linear_insert(int i) {
    const Item v = a_[i];
    int j = i - 1;
    while (less_(v, a_[j])) {
      a_[j + 1] = a_[j];
      --j;
    }
    a_[j + 1] = v;
  }
  void insertion(int lo, int hi) {
    for (int i = lo + 1; i < hi; ++i) {
      if (less(i, lo)) {
        const Item v = a_[i];
        std::copy_backward(a_.begin() + lo, a_.begin() + i, a_.begin() + i + 1);
        a_[lo] = v;
      } else {
        linear_insert(i);
      }
    }
  }
  void heapsort(int lo, int hi) {
    Item* b = a_.data() + lo;
    int len = hi - lo;
    if (len >= 2)
      for (int p = (len - 2) / 2;; --p) {
        sift(b, p, len, b[p]);
        if (p == 0) break;
      }
    while (len > 1) {
      --len;
      const Item v = b[len];
      b[len] = b[0];
      sift(b, 0, len, v);
    }
  }
  void sift(Item* b, int hole, int len, Item v) {
    const int top = hole;
    int c = hole;
    while (c < (len - 1) / 2) {
      c = 2 * (c + 1);
      if (less_(b[c], b[c - 1])) --c;
      b[hole] = b[c];
      hole = c;
    }
    if ((len & 1) == 0 && c == (len - 2) / 2) {
      c = 2 * (c + 1);
      b[hole] = b[c - 1];
      hole = c - 1;
    }
    int par = (hole - 1) / 2;
    while (hole > top && less_(b[par], v)) {
      b[hole] = b[par];
      hole = par;
      par = (hole - 1) / 2;
    }
    b[hole] = v;
  }

  std::vector<Item>& a_;
  KeyLess less_;
  int heapsorts_ = 0;
};

// McIlroy's "killer adversary": keys decided lazily while std::sort runs, so that it
// partitions as badly as possible. Returns the keys, by original position.
std::vector<int> quicksort_killer_keys(int n) {
  const int gas = n;
  std::vector<int> key(n, gas);
  int solid = 0, candidate = -1;
  std::vector<int> ids(n);
  std::iota(ids.begin(), ids.end(), 0);
  std::sort(ids.begin(), ids.end(), [&](int x, int y) {
    if (key[x] == gas && key[y] == gas) key[x == candidate ? x : y] = solid++;
    if (key[x] == gas) candidate = x;
    else if (key[y] == gas) candidate = y;
    return key[x] < key[y];
  });
  for (int& k : key)
    if (k == gas) k = solid++;
  return key;
}

TEST(Introsort, EverySizeUpTo300WithTies) {
  Rng rng(71);
  for (int n = 0; n <= 300; ++n)
    for (int rep = 0; rep < 6; ++rep) {
      const std::vector<Item> items = random_items(rng, n);
      ASSERT_EQ(std_sorted(items), port_sorted(items)) << "n=" << n;
    }
}

TEST(Introsort, AroundTheInsertionThreshold) {
  Rng rng(72);
  for (int n = 12; n <= 40; ++n)
    for (int rep = 0; rep < 300; ++rep) {
      const std::vector<Item> items = random_items(rng, n);
      ASSERT_EQ(std_sorted(items), port_sorted(items)) << "n=" << n;
    }
}

TEST(Introsort, RandomLargeArrays) {
  Rng rng(73);
  for (int i = 0; i < 1500; ++i) {
    const int n = uniform_int(rng, 0, 2000);
    const std::vector<Item> items = random_items(rng, n);
    ASSERT_EQ(std_sorted(items), port_sorted(items)) << "n=" << n;
  }
}

TEST(Introsort, StructuredInputs) {
  for (int n : {16, 17, 31, 32, 33, 100, 257, 1000, 2000}) {
    std::vector<std::vector<Item>> inputs(6, std::vector<Item>(n));
    for (int i = 0; i < n; ++i) {
      inputs[0][i] = {i, 0, i};                          // sorted
      inputs[1][i] = {n - i, 0, i};                      // reversed
      inputs[2][i] = {7, 3, i};                          // all equal
      inputs[3][i] = {std::min(i, n - 1 - i), 0, i};     // organ pipe
      inputs[4][i] = {i % 5, i % 3, i};                  // sawtooth
      inputs[5][i] = {i % 2 ? i : n - i, i % 2, i};      // interleaved
    }
    for (const std::vector<Item>& items : inputs) ASSERT_EQ(std_sorted(items), port_sorted(items)) << "n=" << n;
  }
}

TEST(Introsort, ModelMatchesLibstdcxxComparisonForComparison) {
  // The model is only trusted below because it makes the very same calls as std::sort.
  Rng rng(74);
  for (int i = 0; i < 300; ++i) {
    std::vector<Item> items = random_items(rng, uniform_int(rng, 0, 600));
    std::vector<Comparison> std_log, model_log;
    const std::vector<Item> expected = std_sorted(items, &std_log);
    IntrosortModel(items, &model_log).sort();
    ASSERT_EQ(items, expected);
    ASSERT_EQ(model_log, std_log);
  }
}

TEST(Introsort, HeapsortFallbackOnKillerSequences) {
  int fallback_inputs = 0;
  for (int n : {64, 100, 333, 500, 1000, 1999, 2000}) {
    const std::vector<int> keys = quicksort_killer_keys(n);
    for (const int divisor : {1, 2, 5}) {  // distinct keys, then pairs and runs of ties
      std::vector<Item> items(n);
      for (int i = 0; i < n; ++i) items[i] = {keys[i] / divisor, 0, i};
      std::vector<Comparison> std_log, model_log;
      const std::vector<Item> expected = std_sorted(items, &std_log);
      ASSERT_EQ(port_sorted(items), expected) << "n=" << n << " divisor " << divisor;
      std::vector<Item> modelled = items;
      IntrosortModel model(modelled, &model_log);
      model.sort();
      ASSERT_EQ(modelled, expected);
      ASSERT_EQ(model_log, std_log);
      if (divisor == 1) {
        EXPECT_GT(model.heapsorts(), 0) << "n=" << n << " did not reach the depth limit";
      }
      fallback_inputs += model.heapsorts() > 0;
    }
  }
  EXPECT_GE(fallback_inputs, 7);
}

TEST(Introsort, HeapSortEqualsPartialSortOfTheWholeRange) {
  // libstdc++'s fallback is std::__partial_sort(first, last, last).
  Rng rng(75);
  for (int i = 0; i < 2000; ++i) {
    std::vector<Item> items = random_items(rng, uniform_int(rng, 0, 300));
    std::vector<Item> expected = items;
    std::partial_sort(expected.begin(), expected.end(), expected.end(), KeyLess{});
    arith::introsort_detail::heap_sort(items.data(), items.data() + items.size(), KeyLess{});
    ASSERT_EQ(items, expected) << "n=" << items.size();
  }
}


// The level-by-level formulation (introsort_parallel.hpp) as the CUDA quadtree kernel runs it:
// its block sort body on the host executor.
std::vector<Item> level_sorted(std::vector<Item> items) {
  const int n = static_cast<int>(items.size());
  std::vector<int> scratch(2 * static_cast<size_t>(n) + 1);
  std::vector<Item> out(items.size());
  cuda::kernels::BlockSortShared shared;
  cuda::kernels::block_libstdcxx_sort(cuda::exec::HostBlock({0, 0, 0}, 256, cuda::exec::ThreadOrder::Forward), shared,
                                      items.data(), n, scratch.data(), out.data(), KeyLess{});
  return items;
}

TEST(IntrosortByLevels, EqualsLibstdcxxWithTies) {
  Rng rng(81);
  for (int n = 0; n <= 300; ++n)
    for (int rep = 0; rep < 6; ++rep) {
      const std::vector<Item> items = random_items(rng, n);
      ASSERT_EQ(std_sorted(items), level_sorted(items)) << "n=" << n;
    }
  for (int i = 0; i < 600; ++i) {
    const std::vector<Item> items = random_items(rng, uniform_int(rng, 0, 2000));
    ASSERT_EQ(std_sorted(items), level_sorted(items)) << "n=" << items.size();
  }
}

TEST(IntrosortByLevels, StructuredAndKillerInputs) {
  for (int n : {16, 17, 31, 32, 33, 100, 257, 1000, 2000}) {
    std::vector<std::vector<Item>> inputs(6, std::vector<Item>(n));
    for (int i = 0; i < n; ++i) {
      inputs[0][i] = {i, 0, i};
      inputs[1][i] = {n - i, 0, i};
      inputs[2][i] = {7, 3, i};
      inputs[3][i] = {std::min(i, n - 1 - i), 0, i};
      inputs[4][i] = {i % 5, i % 3, i};
      inputs[5][i] = {i % 2 ? i : n - i, i % 2, i};
    }
    for (const std::vector<Item>& items : inputs) ASSERT_EQ(std_sorted(items), level_sorted(items)) << "n=" << n;
  }
  for (int n : {64, 100, 333, 1000, 2000}) {  // these reach the heapsort fallback
    const std::vector<int> keys = quicksort_killer_keys(n);
    for (const int divisor : {1, 2, 5}) {
      std::vector<Item> items(n);
      for (int i = 0; i < n; ++i) items[i] = {keys[i] / divisor, 0, i};
      ASSERT_EQ(std_sorted(items), level_sorted(items)) << "n=" << n << " divisor " << divisor;
    }
  }
}

}  // namespace
}  // namespace orbgpu::test
