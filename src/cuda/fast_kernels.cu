// FAST scores per pixel, then per-cell suppression with the ini/min threshold fallback and
// compaction in ORB-SLAM3's candidate order (host twin: portable::fast_window per cell).
#include "cuda_check.hpp"
#include "device_frame.hpp"
#include "orbgpu/arith/fast.hpp"

namespace orbgpu::cuda {
namespace {

constexpr int kTileW = 32, kTileH = 8;
constexpr int kCellThreads = 256;

__global__ void fast_score_kernel(DeviceFrame f) {
  // The first kernel of a frame clears the error words the later kernels may raise.
  if (blockIdx.x == 0 && blockIdx.y == 0 && blockIdx.z == 0 && threadIdx.x < f.images && threadIdx.y == 0)
    reinterpret_cast<OutHeader*>(f.output + f.out_header[threadIdx.x])->pad[0] = kNoError;
  const DeviceLevel& d = f.levels[blockIdx.z];
  const int x = blockIdx.x * kTileW + threadIdx.x;
  const int y = blockIdx.y * kTileH + threadIdx.y;
  if (x >= d.w || y >= d.h) return;
  int s = 0;
  if (x >= arith::kFastRadius && x < d.w - arith::kFastRadius && y >= arith::kFastRadius &&
      y < d.h - arith::kFastRadius)
    s = arith::fast_score(f.image_arena + d.pixels + static_cast<long long>(y) * d.w + x, d.w);
  f.scores[d.scores + static_cast<long long>(y) * d.w + x] = static_cast<std::int16_t>(s);
}

__global__ void fast_cell_kernel(DeviceFrame f) {
  const DeviceCell cell = f.cells[blockIdx.x];
  const DeviceLevel& d = f.levels[cell.level];
  const std::int16_t* scores = f.scores + d.scores;
  const arith::PixelZone z = cell.zone;
  const int zw = z.x1 - z.x0 + 1;
  const int total = zw * (z.y1 - z.y0 + 1);

  const int ini = arith::fast_clamp_threshold(f.ini_threshold);
  int any = 0;
  for (int idx = threadIdx.x; idx < total && !any; idx += blockDim.x)
    any = arith::fast_keep(scores, d.w, z.x0 + idx % zw, z.y0 + idx / zw, z, ini);
  // The fallback threshold applies only to cells whose first pass kept nothing.
  const int t = __syncthreads_or(any) ? ini : arith::fast_clamp_threshold(f.min_threshold);

  __shared__ int warp_counts[kCellThreads / 32];
  __shared__ int base;
  if (threadIdx.x == 0) base = 0;
  __syncthreads();
  const int lane = threadIdx.x & 31, warp = threadIdx.x >> 5;
  for (int chunk = 0; chunk < total; chunk += blockDim.x) {
    const int idx = chunk + threadIdx.x;
    const int x = z.x0 + idx % zw, y = z.y0 + idx / zw;
    const bool keep = idx < total && arith::fast_keep(scores, d.w, x, y, z, t);
    const unsigned ballot = __ballot_sync(0xffffffffu, keep);
    if (lane == 0) warp_counts[warp] = __popc(ballot);
    __syncthreads();
    int offset = base;
    for (int w = 0; w < warp; ++w) offset += warp_counts[w];
    offset += __popc(ballot & ((1u << lane) - 1u));
    if (keep && offset < cell.slot_capacity) {
      const int s = scores[static_cast<long long>(y) * d.w + x];
      f.slots[cell.slot + offset] = arith::Candidate{
          static_cast<float>(x - d.grid.min_x), static_cast<float>(y - d.grid.min_y), static_cast<float>(s)};
    }
    __syncthreads();
    if (threadIdx.x == 0)
      for (int w = 0; w < kCellThreads / 32; ++w) base += warp_counts[w];
    __syncthreads();
  }
  if (threadIdx.x == 0) {
    f.cell_counts[blockIdx.x] = base < cell.slot_capacity ? base : cell.slot_capacity;
    if (base > cell.slot_capacity)
      atomicExch(reinterpret_cast<int*>(f.output + f.out_header[0]) + 2, kCellCapacity);
  }
}

}  // namespace

void launch_fast_scores(const DeviceFrame& f, const FramePlan& plan, cudaStream_t stream) {
  const dim3 grid((plan.max_w + kTileW - 1) / kTileW, (plan.max_h + kTileH - 1) / kTileH,
                  static_cast<unsigned>(plan.levels.size()));
  fast_score_kernel<<<grid, dim3(kTileW, kTileH), 0, stream>>>(f);
  ORBGPU_CUDA_CHECK_LAUNCH();
}

void launch_fast_cells(const DeviceFrame& f, const FramePlan& plan, cudaStream_t stream) {
  if (plan.cells.empty()) return;
  fast_cell_kernel<<<static_cast<unsigned>(plan.cells.size()), kCellThreads, 0, stream>>>(f);
  ORBGPU_CUDA_CHECK_LAUNCH();
}

}  // namespace orbgpu::cuda
