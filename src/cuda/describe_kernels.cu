// Output order (lapping area split), then orientation and steered BRIEF, one warp per keypoint,
// written straight into the output buffer (host twin: HostPipeline::extract's assembly).
#include <cub/block/block_scan.cuh>

#include "cuda_check.hpp"
#include "device_frame.hpp"
#include "orbgpu/arith/brief.hpp"
#include "orbgpu/arith/brief_pattern.hpp"
#include "orbgpu/arith/lapping.hpp"
#include "orbgpu/arith/orientation.hpp"
#include "orbgpu/arith/sincos.hpp"

namespace orbgpu::cuda {
namespace {

constexpr int kSlotThreads = 256;
constexpr int kDescribeWarps = 4;

__device__ std::int8_t d_pattern[arith::kBriefPairs * 4];

// One block per image: the k-th keypoint of the image (level-major, node order) goes to slot
// mono_before when outside the lapping area, n - 1 - lap_before inside it.
__global__ void output_slots_kernel(DeviceFrame f) {
  const int image = blockIdx.x;
  using Scan = cub::BlockScan<int, kSlotThreads>;
  __shared__ typename Scan::TempStorage scan_storage;
  __shared__ int lap_base, seen_base;
  const int lap0 = f.params->lap_begin[image], lap1 = f.params->lap_end[image];
  int n = 0;
  for (int l = 0; l < f.nlevels; ++l) n += f.level_counts[image * f.nlevels + l];
  if (threadIdx.x == 0) {
    lap_base = 0;
    seen_base = 0;
  }
  __syncthreads();
  for (int l = 0; l < f.nlevels; ++l) {
    const int li = image * f.nlevels + l;
    const DeviceLevel& d = f.levels[li];
    const int count = f.level_counts[li];
    for (int k0 = 0; k0 < count; k0 += kSlotThreads) {
      const int k = k0 + threadIdx.x;
      bool in_area = false;
      if (k < count) {
        const float x = arith::to_level0(f.keypoints[d.keypoints + k].x, d.scale, l);
        in_area = arith::in_lapping_area(x, lap0, lap1);
      }
      int lap_before, chunk_laps;
      Scan(scan_storage).ExclusiveSum(in_area ? 1 : 0, lap_before, chunk_laps);
      if (k < count) {
        const int lap_total_before = lap_base + lap_before;
        const int mono_before = seen_base + threadIdx.x - lap_total_before;
        f.output_slots[d.keypoints + k] = arith::output_slot(in_area, mono_before, lap_total_before, n);
      }
      __syncthreads();
      if (threadIdx.x == 0) {
        lap_base += chunk_laps;
        seen_base += count - k0 < kSlotThreads ? count - k0 : kSlotThreads;
      }
      __syncthreads();
    }
  }
  if (threadIdx.x == 0) {
    OutHeader* h = reinterpret_cast<OutHeader*>(f.output + f.out_header[image]);
    h->count = n;
    h->mono = n - lap_base;
  }
}

__global__ void describe_kernel(DeviceFrame f, int total_slots) {
  const int warp_id = blockIdx.x * kDescribeWarps + threadIdx.x / 32;
  const int lane = threadIdx.x & 31;
  if (warp_id >= total_slots) return;
  int li = 0;
  while (li + 1 < f.n_levels && f.levels[li + 1].keypoints <= warp_id) ++li;
  const DeviceLevel& d = f.levels[li];
  const int k = warp_id - d.keypoints;
  if (k >= f.level_counts[li]) return;

  const arith::Candidate kp = f.keypoints[d.keypoints + k];
  const int cx = arith::round_even(kp.x), cy = arith::round_even(kp.y);

  // Intensity centroid: lane u + 15 sums column u of the disc (integer sums are exact in any order).
  const std::uint8_t* centre = f.image_arena + d.pixels + static_cast<long long>(cy) * d.w + cx;
  int m10 = 0, m01 = 0;
  const int u = lane - arith::kHalfPatch;
  if (lane < 2 * arith::kHalfPatch + 1) {
    m10 = u * centre[u];
    for (int v = 1; v <= arith::kHalfPatch; ++v) {
      if (u < -arith::patch_umax(v) || u > arith::patch_umax(v)) continue;
      const int a = centre[u + v * d.w], b = centre[u - v * d.w];
      m10 += u * (a + b);
      m01 += v * (a - b);
    }
  }
  for (int off = 16; off > 0; off >>= 1) {
    m10 += __shfl_xor_sync(0xffffffffu, m10, off);
    m01 += __shfl_xor_sync(0xffffffffu, m01, off);
  }
  const float angle = arith::fast_atan2_deg(static_cast<float>(m01), static_cast<float>(m10));
  const arith::SinCos sc = arith::glibc_sincosf(arith::degrees_to_radians(angle));

  // Steered BRIEF: lane handles pairs lane + 32 r; ballot r holds bytes 4r .. 4r+3.
  const std::uint8_t* bcentre = f.blurred + d.blurred + static_cast<long long>(cy) * d.w + cx;
  unsigned my_word = 0;
  for (int r = 0; r < 8; ++r) {
    const std::int8_t* p = d_pattern + 4 * (32 * r + lane);
    const arith::RotatedOffset a = arith::rotate_offset(p[0], p[1], sc.cos, sc.sin, f.rounding);
    const arith::RotatedOffset b = arith::rotate_offset(p[2], p[3], sc.cos, sc.sin, f.rounding);
    const bool bit = bcentre[a.row * d.w + a.col] < bcentre[b.row * d.w + b.col];
    const unsigned word = __ballot_sync(0xffffffffu, bit);
    if (lane == r) my_word = word;
  }
  const int slot = f.output_slots[d.keypoints + k];
  if (lane < 8)
    reinterpret_cast<unsigned*>(f.output + f.out_descriptors[d.image] + 32LL * slot)[lane] = my_word;
  if (lane == 0) {
    OutKeypoint o;
    o.x = arith::to_level0(kp.x, d.scale, d.level);
    o.y = arith::to_level0(kp.y, d.scale, d.level);
    o.size = d.size;
    o.angle = angle;
    o.response = kp.response;
    o.octave = d.level;
    reinterpret_cast<OutKeypoint*>(f.output + f.out_keypoints[d.image])[slot] = o;
  }
}

}  // namespace

void upload_brief_pattern() {
  ORBGPU_CUDA_CHECK(cudaMemcpyToSymbol(d_pattern, arith::kBriefPattern, sizeof(arith::kBriefPattern)));
}

void launch_output_slots(const DeviceFrame& f, const FramePlan& plan, cudaStream_t stream) {
  output_slots_kernel<<<plan.images, kSlotThreads, 0, stream>>>(f);
  ORBGPU_CUDA_CHECK_LAUNCH();
}

void launch_describe(const DeviceFrame& f, const FramePlan& plan, cudaStream_t stream) {
  if (plan.keypoint_count == 0) return;
  const unsigned blocks = (plan.keypoint_count + kDescribeWarps - 1) / kDescribeWarps;
  describe_kernel<<<blocks, kDescribeWarps * 32, 0, stream>>>(f, plan.keypoint_count);
  ORBGPU_CUDA_CHECK_LAUNCH();
}

}  // namespace orbgpu::cuda
