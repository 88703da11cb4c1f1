// Stereo matching on the device (docs/algorithm.md S.3, S.5.3): one warp per left keypoint runs
// the shared per-keypoint steps of arith/stereo.hpp (host twin: src/stereo/portable_matcher.cpp),
// then one block finds the median SAD and removes the outliers. Inputs are the finished
// keypoints and descriptors in the output buffer and the level images in the image arena.
#include "cuda_check.hpp"
#include "device_frame.hpp"
#include "orbgpu/arith/stereo.hpp"

namespace orbgpu::cuda {
namespace {

constexpr int kMatchWarps = 4;
constexpr int kMedianThreads = 512;
constexpr unsigned kFullMask = 0xffffffffu;

struct DevicePoints {
  const OutKeypoint* kps;
  ORBGPU_HD arith::StereoPoint operator[](int j) const { return {kps[j].x, kps[j].y, kps[j].octave}; }
};

struct DeviceLevels {
  const DeviceLevel* table;
  const std::uint8_t* arena;
  int nlevels;
  ORBGPU_HD arith::StereoLevel at(int image, int l) const {
    const DeviceLevel& d = table[image * nlevels + l];
    return {arena + d.pixels, d.w, d.w, d.h};
  }
  ORBGPU_HD arith::StereoLevel left(int l) const { return at(0, l); }
  ORBGPU_HD arith::StereoLevel right(int l) const { return at(1, l); }
};

__device__ const OutHeader& header(const DeviceFrame& f, int image) {
  return *reinterpret_cast<const OutHeader*>(f.output + f.out_header[image]);
}

__device__ arith::StereoParams stereo_params(const DeviceFrame& f) {
  return {f.params->stereo_bf, f.params->stereo_max_d, f.stereo_scales, f.stereo_scales + f.nlevels};
}

__device__ void write_result(const DeviceFrame& f, int i, float u_right, float depth, int sad) {
  float* out = reinterpret_cast<float*>(f.output + f.out_stereo);
  out[i] = u_right;
  out[f.stereo_capacity + i] = depth;
  f.stereo_sads[i] = sad;  // -1: not recorded
}

__global__ void stereo_match_kernel(DeviceFrame f) {
  if (!f.params->stereo_match) return;
  const int i = blockIdx.x * kMatchWarps + threadIdx.x / 32;
  const int lane = threadIdx.x & 31;
  if (i >= header(f, 0).count) return;
  const arith::StereoParams p = stereo_params(f);
  const DevicePoints left{reinterpret_cast<const OutKeypoint*>(f.output + f.out_keypoints[0])};
  const DevicePoints right{reinterpret_cast<const OutKeypoint*>(f.output + f.out_keypoints[1])};
  const auto* left_desc = reinterpret_cast<const std::uint32_t*>(f.output + f.out_descriptors[0]);
  const auto* right_desc = reinterpret_cast<const std::uint32_t*>(f.output + f.out_descriptors[1]);
  const DeviceLevels levels{f.levels, f.image_arena, f.nlevels};

  const arith::StereoLeft l = arith::stereo_left(left[i], p.max_d);
  arith::StereoCandidate best = arith::scan_stereo_candidates(
      l, right, right_desc, header(f, 1).count, left_desc + 8 * i, p.scale, lane, 32);
  for (int off = 16; off > 0; off >>= 1) {
    const arith::StereoCandidate other{__shfl_xor_sync(kFullMask, best.distance, off),
                                       __shfl_xor_sync(kFullMask, best.index, off)};
    best = arith::better_candidate(best, other);
  }
  if (best.index < 0 || best.distance >= arith::kStereoThOrb) {
    if (lane == 0) write_result(f, i, -1.0f, -1.0f, -1);
    return;
  }
  const arith::StereoWindow w = arith::stereo_window(l, right[best.index], levels, p.inv_scale);
  if (w.status != arith::StereoStatus::Recorded) {
    if (lane == 0) {
      write_result(f, i, -1.0f, -1.0f, -1);
      if (w.status == arith::StereoStatus::BadInput)
        reinterpret_cast<OutHeader*>(f.output + f.out_header[0])->pad[0] = kStereoBadInput;
    }
    return;
  }
  const int my_sad = lane < arith::kSadOffsets ? arith::stereo_window_sad(w, levels, lane - arith::kSadHalf) : 0;
  int sads[arith::kSadOffsets];
  for (int k = 0; k < arith::kSadOffsets; ++k) sads[k] = __shfl_sync(kFullMask, my_sad, k);
  if (lane != 0) return;
  const arith::StereoResult r = arith::finish_stereo_match(l, w, sads, p);
  if (r.status == arith::StereoStatus::Recorded)
    write_result(f, i, r.u_right, r.depth, r.sad);
  else
    write_result(f, i, -1.0f, -1.0f, -1);
}

__global__ void stereo_median_kernel(DeviceFrame f) {
  if (!f.params->stereo_match) return;
  __shared__ int coarse[arith::kSadCoarseBins];
  __shared__ int fine[arith::kSadFineBins];
  __shared__ int recorded, rank, bin;
  __shared__ float threshold;
  const int n = header(f, 0).count;
  for (int b = threadIdx.x; b < arith::kSadCoarseBins; b += blockDim.x) coarse[b] = 0;
  for (int b = threadIdx.x; b < arith::kSadFineBins; b += blockDim.x) fine[b] = 0;
  if (threadIdx.x == 0) recorded = 0;
  __syncthreads();
  int mine = 0;
  for (int i = threadIdx.x; i < n; i += blockDim.x) {
    const int sad = f.stereo_sads[i];
    if (sad < 0) continue;
    atomicAdd(&coarse[arith::stereo_coarse_bin(sad)], 1);
    ++mine;
  }
  atomicAdd(&recorded, mine);
  __syncthreads();
  if (recorded == 0) return;  // nothing recorded: nothing to remove
  if (threadIdx.x == 0) {
    int r = recorded / 2;
    bin = arith::select_histogram_rank(coarse, arith::kSadCoarseBins, &r);
    rank = r;
  }
  __syncthreads();
  for (int i = threadIdx.x; i < n; i += blockDim.x) {
    const int sad = f.stereo_sads[i];
    if (sad >= 0 && arith::stereo_coarse_bin(sad) == bin) atomicAdd(&fine[arith::stereo_fine_bin(sad)], 1);
  }
  __syncthreads();
  if (threadIdx.x == 0) {
    int r = rank;
    const int low = arith::select_histogram_rank(fine, arith::kSadFineBins, &r);
    threshold = arith::stereo_outlier_threshold((bin << arith::kSadFineBits) | low);
  }
  __syncthreads();
  float* out = reinterpret_cast<float*>(f.output + f.out_stereo);
  for (int i = threadIdx.x; i < n; i += blockDim.x) {
    const int sad = f.stereo_sads[i];
    if (sad >= 0 && arith::stereo_outlier(sad, threshold)) {
      out[i] = -1.0f;
      out[f.stereo_capacity + i] = -1.0f;
    }
  }
}

}  // namespace

void launch_stereo_matching(const DeviceFrame& f, const FramePlan& plan, cudaStream_t stream) {
  if (plan.images != 2 || plan.stereo_capacity == 0) return;
  const unsigned blocks = (plan.stereo_capacity + kMatchWarps - 1) / kMatchWarps;
  stereo_match_kernel<<<blocks, kMatchWarps * 32, 0, stream>>>(f);
  ORBGPU_CUDA_CHECK_LAUNCH();
  stereo_median_kernel<<<1, kMedianThreads, 0, stream>>>(f);
  ORBGPU_CUDA_CHECK_LAUNCH();
}

}  // namespace orbgpu::cuda
