#include <cuda_runtime.h>

#include <stdexcept>

#include "arith_on_device.hpp"
#include "orbgpu/arith/border.hpp"
#include "orbgpu/arith/brief_pattern.hpp"
#include "orbgpu/arith/cell_grid.hpp"
#include "orbgpu/arith/fast.hpp"
#include "orbgpu/arith/gaussian.hpp"
#include "orbgpu/arith/hd.hpp"
#include "orbgpu/arith/introsort.hpp"
#include "orbgpu/arith/lapping.hpp"
#include "orbgpu/arith/octree.hpp"
#include "orbgpu/arith/octree_parallel.hpp"
#include "orbgpu/arith/orientation.hpp"
#include "orbgpu/arith/stereo.hpp"
#include "cuda/exec/device_executor.cuh"
#include "cuda/kernels/block_sort.hpp"

namespace orbgpu::test {
namespace {

void check(cudaError_t e, const char* what) {
  if (e != cudaSuccess) throw std::runtime_error(std::string(what) + ": " + cudaGetErrorString(e));
}

template <class T>
struct Dev {
  T* p = nullptr;
  explicit Dev(size_t n) { check(cudaMalloc(&p, (n ? n : 1) * sizeof(T)), "cudaMalloc"); }
  Dev(const std::vector<T>& v) : Dev(v.size()) {
    check(cudaMemcpy(p, v.data(), v.size() * sizeof(T), cudaMemcpyHostToDevice), "upload");
  }
  ~Dev() { cudaFree(p); }
  std::vector<T> get(size_t n) const {
    std::vector<T> v(n);
    check(cudaMemcpy(v.data(), p, n * sizeof(T), cudaMemcpyDeviceToHost), "download");
    return v;
  }
};

unsigned blocks(size_t n) { return static_cast<unsigned>((n + 255) / 256); }

// One block sorts each array (offsets[k] .. offsets[k + 1]) in place.
__global__ void block_sort_kernel(arith::OctreeExpansion* items, const int* offsets, int* scratch,
                                  arith::OctreeExpansion* out) {
  __shared__ cuda::kernels::BlockSortShared shared;
  const int lo = offsets[blockIdx.x], n = offsets[blockIdx.x + 1] - lo;
  cuda::kernels::block_libstdcxx_sort(cuda::exec::DeviceBlock{}, shared, items + lo, n, scratch + 2 * lo, out + lo,
                                      arith::octree_detail::ExpansionLess{});
}

__global__ void atan_kernel(const float* y, const float* x, float* out, int n) {
  const int i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i < n) out[i] = arith::fast_atan2_deg(y[i], x[i]);
}
__global__ void sincos_kernel(const float* r, arith::SinCos* out, int n) {
  const int i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i < n) out[i] = arith::glibc_sincosf(r[i]);
}
__global__ void radians_kernel(const float* d, float* out, int n) {
  const int i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i < n) out[i] = arith::degrees_to_radians(d[i]);
}
__global__ void pattern_kernel(const float* c, const float* s, const std::int8_t* pattern,
                               arith::OffsetRounding rounding, arith::RotatedOffset* out, int n) {
  const int i = blockIdx.x;
  if (i >= n) return;
  for (int m = threadIdx.x; m < 512; m += blockDim.x) {
    const std::int8_t* p = pattern + 2 * m;
    out[i * 512 + m] = arith::rotate_offset(p[0], p[1], c[i], s[i], rounding);
  }
}
__global__ void xtap_kernel(int src, int dst, double scale, arith::ResizeXTap* out) {
  const int i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i < dst) out[i] = arith::resize_x_tap(i, scale, src);
}
__global__ void ytap_kernel(int src, int dst, double scale, arith::ResizeYTap* out) {
  const int i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i < dst) out[i] = arith::resize_y_tap(i, scale, src);
}

// Variant 1: the first formulation (sentinels, imin/imax), which ptxas of CUDA 13.0 miscompiles
// for sm_90 (see arith/fast.hpp); 2: the header's comparisons with the arc loop kept rolled.
__device__ int score_from_d_variant(const int* d, int variant) {
  int best = -1000;
  if (variant == 1) {
    for (int s = 0; s < 16; ++s) {
      int lo = 1000, hi = -1000;
      for (int j = 0; j < 9; ++j) {
        const int v = d[(s + j) & 15];
        lo = arith::imin(lo, v);
        hi = arith::imax(hi, v);
      }
      best = arith::imax(best, arith::imax(lo, -hi));
    }
  } else {
#pragma unroll 1
    for (int s = 0; s < 16; ++s) {
      int lo = d[s], hi = d[s];
      for (int j = 1; j < 9; ++j) {
        const int v = d[(s + j) & 15];
        if (v < lo) lo = v;
        if (v > hi) hi = v;
      }
      if (lo > best) best = lo;
      if (-hi > best) best = -hi;
    }
  }
  return best - 1;
}

__global__ void fast_score_kernel(const std::uint8_t* img, int w, int h, int variant, int* out) {
  const int x = blockIdx.x * blockDim.x + threadIdx.x, y = blockIdx.y;
  if (x >= w) return;
  int s = 0;
  if (x >= 3 && x < w - 3 && y >= 3 && y < h - 3) {
    const std::uint8_t* p = img + y * w + x;
    if (variant == 0) {
      s = arith::fast_score(p, w);
    } else {
      int d[16];
      for (int k = 0; k < 16; ++k) d[k] = p[0] - p[arith::fast_ring_dy(k) * w + arith::fast_ring_dx(k)];
      s = score_from_d_variant(d, variant);
    }
  }
  out[y * w + x] = s;
}

}  // namespace

std::vector<int> device_fast_scores(const std::vector<std::uint8_t>& image, int w, int h, int variant) {
  const Dev<std::uint8_t> img(image);
  Dev<int> out(image.size());
  fast_score_kernel<<<dim3((w + 127) / 128, h), 128>>>(img.p, w, h, variant, out.p);
  check(cudaGetLastError(), "fast_score_kernel");
  return out.get(image.size());
}

std::vector<float> device_fast_atan2(const std::vector<float>& y, const std::vector<float>& x) {
  const Dev<float> dy(y), dx(x);
  Dev<float> out(y.size());
  atan_kernel<<<blocks(y.size()), 256>>>(dy.p, dx.p, out.p, static_cast<int>(y.size()));
  check(cudaGetLastError(), "atan_kernel");
  return out.get(y.size());
}

std::vector<arith::SinCos> device_sincos(const std::vector<float>& radians) {
  const Dev<float> r(radians);
  Dev<arith::SinCos> out(radians.size());
  sincos_kernel<<<blocks(radians.size()), 256>>>(r.p, out.p, static_cast<int>(radians.size()));
  check(cudaGetLastError(), "sincos_kernel");
  return out.get(radians.size());
}

std::vector<float> device_degrees_to_radians(const std::vector<float>& degrees) {
  const Dev<float> d(degrees);
  Dev<float> out(degrees.size());
  radians_kernel<<<blocks(degrees.size()), 256>>>(d.p, out.p, static_cast<int>(degrees.size()));
  check(cudaGetLastError(), "radians_kernel");
  return out.get(degrees.size());
}

std::vector<arith::RotatedOffset> device_rotated_pattern(const std::vector<float>& cos_a,
                                                         const std::vector<float>& sin_a,
                                                         arith::OffsetRounding rounding) {
  const Dev<float> c(cos_a), s(sin_a);
  const Dev<std::int8_t> pattern(std::vector<std::int8_t>(arith::kBriefPattern, arith::kBriefPattern + 1024));
  Dev<arith::RotatedOffset> out(cos_a.size() * 512);
  pattern_kernel<<<static_cast<unsigned>(cos_a.size()), 128>>>(c.p, s.p, pattern.p, rounding, out.p,
                                                                 static_cast<int>(cos_a.size()));
  check(cudaGetLastError(), "pattern_kernel");
  return out.get(cos_a.size() * 512);
}

std::vector<arith::ResizeXTap> device_resize_x_taps(int src_w, int dst_w) {
  Dev<arith::ResizeXTap> out(dst_w);
  xtap_kernel<<<blocks(dst_w), 256>>>(src_w, dst_w, arith::resize_scale(src_w, dst_w), out.p);
  check(cudaGetLastError(), "xtap_kernel");
  return out.get(dst_w);
}

std::vector<arith::ResizeYTap> device_resize_y_taps(int src_h, int dst_h) {
  Dev<arith::ResizeYTap> out(dst_h);
  ytap_kernel<<<blocks(dst_h), 256>>>(src_h, dst_h, arith::resize_scale(src_h, dst_h), out.p);
  check(cudaGetLastError(), "ytap_kernel");
  return out.get(dst_h);
}

std::vector<arith::OctreeExpansion> device_block_sort(const std::vector<arith::OctreeExpansion>& items,
                                                     const std::vector<int>& offsets) {
  Dev<arith::OctreeExpansion> a(items), out(items.size());
  const Dev<int> off(offsets);
  Dev<int> scratch(2 * items.size());
  block_sort_kernel<<<static_cast<unsigned>(offsets.size() - 1), 1024>>>(a.p, off.p, scratch.p, out.p);
  check(cudaGetLastError(), "block_sort_kernel");
  return a.get(items.size());
}

}  // namespace orbgpu::test
