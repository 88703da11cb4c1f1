// Pyramid levels (bilinear downscale) and the descriptor blur; per-pixel kernels over the
// shared arithmetic of include/orbgpu/arith (host twins: src/portable/portable_stages.cpp).
#include "cuda_check.hpp"
#include "device_frame.hpp"
#include "orbgpu/arith/gaussian.hpp"
#include "orbgpu/arith/resize.hpp"

namespace orbgpu::cuda {
namespace {

constexpr int kTileW = 32, kTileH = 8;

__global__ void resize_level_kernel(DeviceFrame f, int level) {
  const DeviceLevel& d = f.levels[blockIdx.z * f.nlevels + level];
  const int x = blockIdx.x * kTileW + threadIdx.x;
  const int y = blockIdx.y * kTileH + threadIdx.y;
  if (x >= d.w || y >= d.h) return;
  const DeviceLevel& s = f.levels[d.prev];  // never empty when d is not
  const std::uint8_t* src = f.image_arena + s.pixels;
  std::uint8_t v;
  switch (static_cast<arith::ResizeKind>(d.resize_kind)) {
    case arith::ResizeKind::Copy: v = src[y * s.w + x]; break;
    case arith::ResizeKind::Area2x: v = arith::area2x_pixel(src, s.w, x, y); break;
    default: v = arith::resize_pixel(src, s.w, f.xtaps[d.xtaps + x], f.ytaps[d.ytaps + y]); break;
  }
  f.image_arena[d.pixels + static_cast<long long>(y) * d.w + x] = v;
}

__global__ void blur_kernel(DeviceFrame f) {
  const DeviceLevel& d = f.levels[blockIdx.z];
  const int x = blockIdx.x * kTileW + threadIdx.x;
  const int y = blockIdx.y * kTileH + threadIdx.y;
  if (x >= d.w || y >= d.h) return;
  f.blurred[d.blurred + static_cast<long long>(y) * d.w + x] =
      arith::gauss_pixel(f.image_arena + d.pixels, d.w, d.w, d.h, x, y);
}

}  // namespace

void launch_resize_level(const DeviceFrame& f, const FramePlan& plan, int level, cudaStream_t stream) {
  int w = 0, h = 0;
  for (int i = 0; i < plan.images; ++i) {
    w = std::max(w, plan.level(i, level).w);
    h = std::max(h, plan.level(i, level).h);
  }
  if (w == 0 || h == 0) return;  // levels that round to no pixels
  const dim3 grid((w + kTileW - 1) / kTileW, (h + kTileH - 1) / kTileH, plan.images);
  resize_level_kernel<<<grid, dim3(kTileW, kTileH), 0, stream>>>(f, level);
  ORBGPU_CUDA_CHECK_LAUNCH();
}

void launch_blur(const DeviceFrame& f, const FramePlan& plan, cudaStream_t stream) {
  const dim3 grid((plan.max_w + kTileW - 1) / kTileW, (plan.max_h + kTileH - 1) / kTileH,
                  static_cast<unsigned>(plan.levels.size()));
  blur_kernel<<<grid, dim3(kTileW, kTileH), 0, stream>>>(f);
  ORBGPU_CUDA_CHECK_LAUNCH();
}

}  // namespace orbgpu::cuda
