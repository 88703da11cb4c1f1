// The host executor's collectives and the block sort kernel body run by it.
#include <random>

#include <gtest/gtest.h>

#include "cuda/exec/host_executor.hpp"
#include "cuda/kernels/block_sort.hpp"
#include "orbgpu/arith/introsort.hpp"
#include "orbgpu/arith/octree.hpp"

namespace orbgpu::test {
namespace {

using cuda::exec::HostBlock;
using cuda::exec::HostWarp;
using cuda::exec::ThreadOrder;

const ThreadOrder kOrders[] = {ThreadOrder::Forward, ThreadOrder::Reverse};

TEST(HostExecutor, ScanEmitGivesExclusiveOffsetsAcrossChunks) {
  for (const ThreadOrder order : kOrders)
    for (const int count : {0, 1, 63, 64, 65, 1000}) {
      const HostBlock b({0, 0, 0}, 64, order);
      std::vector<int> offsets(static_cast<size_t>(count), -1);
      const int total = cuda::exec::scan_emit(
          b, count, [](int i) { return i % 3; }, [&](int i, int offset) { offsets[static_cast<size_t>(i)] = offset; });
      int expected = 0;
      for (int i = 0; i < count; ++i) {
        ASSERT_EQ(offsets[static_cast<size_t>(i)], expected) << count << " at " << i;
        expected += i % 3;
      }
      EXPECT_EQ(total, expected);
    }
}

TEST(HostExecutor, WarpButterflyCombinesInTheDeviceOrder) {
  const HostWarp w(0, ThreadOrder::Forward);
  HostWarp::Local<int> v(w);
  w.each([&](int lane) { v[lane] = lane; });
  // A non-commutative operation shows the operand order: lane l combines (own, partner).
  w.butterfly(v, [](int a, int b) { return a * 7 + b; });
  HostWarp::Local<int> expected(w);
  w.each([&](int lane) { expected[lane] = lane; });
  for (int off = 16; off > 0; off >>= 1) {
    HostWarp::Local<int> before = expected;
    for (int lane = 0; lane < 32; ++lane) expected[lane] = before[lane] * 7 + before[lane ^ off];
  }
  for (int lane = 0; lane < 32; ++lane) EXPECT_EQ(v[lane], expected[lane]) << lane;
  HostWarp::Local<int> flags(w);
  w.each([&](int lane) { flags[lane] = lane % 5 == 0; });
  EXPECT_EQ(w.ballot(flags), 0x42108421u);
  HostWarp::Local<int> ones(w);
  w.each([&](int lane) { ones[lane] = 1; });
  EXPECT_EQ(w.sum(ones), 32);
}

// The quadtree's block sort kernel against libstdc++'s introsort (the host replica), ties
// included: sizes around the insertion threshold, large arrays, all-equal keys, and more
// recursion ranges than the block's table holds.
TEST(HostExecutor, BlockSortKernelEqualsLibstdcxx) {
  std::mt19937 rng(11);
  for (const ThreadOrder order : kOrders)
    for (int k = 0; k < 160; ++k) {
      const int n = k < 60 ? k : std::uniform_int_distribution<int>(0, k % 7 == 0 ? 6000 : 700)(rng);
      const int counts = std::uniform_int_distribution<int>(1, k % 3 == 0 ? 3 : 200)(rng);
      const int x0s = std::uniform_int_distribution<int>(1, k % 4 == 0 ? 1 : 8)(rng);
      std::vector<arith::OctreeExpansion> items;
      for (int i = 0; i < n; ++i)
        items.push_back({std::uniform_int_distribution<int>(1, counts)(rng),
                         std::uniform_int_distribution<int>(0, x0s - 1)(rng), i});
      std::vector<arith::OctreeExpansion> expected = items, out(items.size());
      arith::libstdcxx_sort(expected.data(), n, arith::octree_detail::ExpansionLess{});
      std::vector<int> scratch(2 * items.size() + 1);
      cuda::kernels::BlockSortShared shared;
      cuda::kernels::block_libstdcxx_sort(HostBlock({0, 0, 0}, 1024, order), shared, items.data(), n, scratch.data(),
                                          out.data(), arith::octree_detail::ExpansionLess{});
      for (int i = 0; i < n; ++i)
        ASSERT_TRUE(expected[i].count == items[i].count && expected[i].x0 == items[i].x0 &&
                    expected[i].node == items[i].node)
            << "array " << k << " (n " << n << ") differs at " << i;
    }
}

}  // namespace
}  // namespace orbgpu::test
