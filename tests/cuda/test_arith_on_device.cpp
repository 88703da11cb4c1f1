// On a GPU: the shared arithmetic gives the same bits in kernels as on the host.
#include <cstring>
#include <iostream>
#include <random>
#include <sstream>

#include "arith_on_device.hpp"
#include "orbgpu/arith/introsort.hpp"
#include "orbgpu/arith/octree.hpp"
#include "cuda_test_support.hpp"
#include "orbgpu/arith/brief_pattern.hpp"
#include "orbgpu/arith/fast.hpp"
#include "orbgpu/arith/orientation.hpp"

namespace orbgpu::test {
namespace {

bool same_bits(float a, float b) { return std::memcmp(&a, &b, 4) == 0; }

TEST(ArithOnDevice, FastAtan2) {
  ORBGPU_REQUIRE_GPU();
  std::mt19937 rng(1);
  std::uniform_int_distribution<int> moment(-624240, 624240);
  std::vector<float> y, x;
  for (int i = 0; i < 1 << 20; ++i) {
    y.push_back(static_cast<float>(moment(rng)));
    x.push_back(static_cast<float>(moment(rng)));
  }
  for (float a : {0.f, 1.f, -1.f, 624240.f}) for (float b : {0.f, 1.f, -1.f, -624240.f}) { y.push_back(a); x.push_back(b); }
  const std::vector<float> d = device_fast_atan2(y, x);
  int mismatches = 0;
  for (size_t i = 0; i < y.size(); ++i) mismatches += !same_bits(d[i], arith::fast_atan2_deg(y[i], x[i]));
  EXPECT_EQ(mismatches, 0);
}

TEST(ArithOnDevice, SinCosAndRadiansOverEveryDegreeStep) {
  ORBGPU_REQUIRE_GPU();
  std::vector<float> degrees;
  // Every 97th binary32 value in [0, 360) plus the integers.
  for (std::uint32_t bits = 0; ; bits += 97) {
    float f;
    std::memcpy(&f, &bits, 4);
    if (!(f < 360.f)) break;
    degrees.push_back(f);
  }
  for (int i = 0; i < 360; ++i) degrees.push_back(static_cast<float>(i));
  const std::vector<float> rad = device_degrees_to_radians(degrees);
  const std::vector<arith::SinCos> sc = device_sincos(rad);
  int mismatches = 0;
  for (size_t i = 0; i < degrees.size(); ++i) {
    const float r = arith::degrees_to_radians(degrees[i]);
    const arith::SinCos h = arith::glibc_sincosf(r);
    mismatches += !same_bits(rad[i], r) || !same_bits(sc[i].sin, h.sin) || !same_bits(sc[i].cos, h.cos);
  }
  EXPECT_EQ(mismatches, 0) << "of " << degrees.size();
}

TEST(ArithOnDevice, RotatedPatternBothRoundings) {
  ORBGPU_REQUIRE_GPU();
  std::mt19937 rng(2);
  std::uniform_real_distribution<float> angle(0.f, 360.f);
  std::vector<float> c, s;
  for (int i = 0; i < 4096; ++i) {
    const arith::SinCos v = arith::glibc_sincosf(arith::degrees_to_radians(angle(rng)));
    c.push_back(v.cos);
    s.push_back(v.sin);
  }
  for (arith::OffsetRounding r : {arith::OffsetRounding::Separate, arith::OffsetRounding::Fused}) {
    const std::vector<arith::RotatedOffset> d = device_rotated_pattern(c, s, r);
    int mismatches = 0;
    for (size_t i = 0; i < c.size(); ++i)
      for (int m = 0; m < 512; ++m) {
        const arith::RotatedOffset h = arith::rotate_offset(arith::kBriefPattern[2 * m], arith::kBriefPattern[2 * m + 1], c[i], s[i], r);
        mismatches += h.row != d[i * 512 + m].row || h.col != d[i * 512 + m].col;
      }
    EXPECT_EQ(mismatches, 0) << static_cast<int>(r);
  }
}

TEST(ArithOnDevice, FastScoreEveryPixel) {
  ORBGPU_REQUIRE_GPU();
  for (int variant = 0; variant < 3; ++variant) {
    int mismatches = 0, first_x = -1, first_y = -1, dev = 0, host = 0;
    for (int seed = 1; seed <= 3; ++seed) {
      const cv::Mat img = textured_image(301, 203, seed);
      const std::vector<std::uint8_t> bytes(img.datastart, img.dataend);
      const std::vector<int> d = device_fast_scores(bytes, img.cols, img.rows, variant);
      for (int y = 3; y < img.rows - 3; ++y)
        for (int x = 3; x < img.cols - 3; ++x) {
          const int h = arith::fast_score(img.ptr(y) + x, static_cast<int>(img.step));
          if (h != d[y * img.cols + x] && mismatches++ == 0) {
            first_x = x;
            first_y = y;
            dev = d[y * img.cols + x];
            host = h;
          }
        }
    }
    std::ostringstream where;
    where << "variant " << variant << ": " << mismatches << " mismatches, first at (" << first_x << ","
          << first_y << ") device " << dev << " host " << host;
    if (variant == 1) {
      // The form ptxas of CUDA 13.0 miscompiles for sm_90 (arith/fast.hpp): reported, not required,
      // so the log shows when a toolchain compiles it right again.
      std::cout << "[ INFO     ] miscompiled-by-CUDA-13.0 form, " << where.str() << "\n";
      continue;
    }
    // Variant 0 is what the pipeline uses; variant 2 its rolled-loop twin.
    EXPECT_EQ(mismatches, 0) << where.str();
  }
}

TEST(ArithOnDevice, ResizeTaps) {
  ORBGPU_REQUIRE_GPU();
  std::mt19937 rng(3);
  for (int i = 0; i < 300; ++i) {
    const int src = std::uniform_int_distribution<int>(2, 5000)(rng);
    const int dst = std::uniform_int_distribution<int>(1, src)(rng);
    const auto dx = device_resize_x_taps(src, dst);
    const auto dy = device_resize_y_taps(src, dst);
    const double scale = arith::resize_scale(src, dst);
    for (int k = 0; k < dst; ++k) {
      const arith::ResizeXTap hx = arith::resize_x_tap(k, scale, src);
      const arith::ResizeYTap hy = arith::resize_y_tap(k, scale, src);
      ASSERT_TRUE(hx.o0 == dx[k].o0 && hx.o1 == dx[k].o1 && hx.w0 == dx[k].w0 && hx.w1 == dx[k].w1) << src << "->" << dst << " x " << k;
      ASSERT_TRUE(hy.r0 == dy[k].r0 && hy.r1 == dy[k].r1 && hy.w0 == dy[k].w0 && hy.w1 == dy[k].w1) << src << "->" << dst << " y " << k;
    }
  }
}

// The quadtree's block sort against libstdc++'s introsort (the host replica), ties included:
// sizes around the insertion threshold, large arrays, all-equal keys and killer-like runs.
TEST(ArithOnDevice, BlockSortEqualsLibstdcxx) {
  ORBGPU_REQUIRE_GPU();
  std::mt19937 rng(11);
  std::vector<arith::OctreeExpansion> items;
  std::vector<int> offsets{0};
  for (int k = 0; k < 400; ++k) {
    const int n = k < 100 ? k : std::uniform_int_distribution<int>(0, k % 7 == 0 ? 6000 : 700)(rng);
    const int counts = std::uniform_int_distribution<int>(1, k % 3 == 0 ? 3 : 200)(rng);
    const int x0s = std::uniform_int_distribution<int>(1, k % 4 == 0 ? 1 : 8)(rng);
    for (int i = 0; i < n; ++i)
      items.push_back({std::uniform_int_distribution<int>(1, counts)(rng),
                       std::uniform_int_distribution<int>(0, x0s - 1)(rng), i});
    offsets.push_back(static_cast<int>(items.size()));
  }
  const std::vector<arith::OctreeExpansion> got = device_block_sort(items, offsets);
  for (size_t k = 0; k + 1 < offsets.size(); ++k) {
    std::vector<arith::OctreeExpansion> expected(items.begin() + offsets[k], items.begin() + offsets[k + 1]);
    arith::libstdcxx_sort(expected.data(), static_cast<int>(expected.size()), arith::octree_detail::ExpansionLess{});
    for (size_t i = 0; i < expected.size(); ++i)
      ASSERT_TRUE(expected[i].count == got[offsets[k] + i].count && expected[i].x0 == got[offsets[k] + i].x0 &&
                  expected[i].node == got[offsets[k] + i].node)
          << "array " << k << " (n " << expected.size() << ") differs at " << i;
  }
}

}  // namespace
}  // namespace orbgpu::test
