#pragma once
// Stereo matching of image 0 against image 1 (docs/algorithm.md S.3, S.5.3): one warp per left
// keypoint runs the shared per-keypoint steps of arith/stereo.hpp, then one block finds the
// median SAD and removes the outliers. Inputs are the finished keypoints and descriptors in
// the output region and the level images in the image arena.
#include "../device_frame.hpp"
#include "../exec/execution.hpp"
#include "orbgpu/arith/stereo.hpp"

namespace orbgpu::cuda::kernels {

inline constexpr int kMatchWarps = 4;
inline constexpr int kMedianThreads = 512;

struct FramePoints {
  const OutKeypoint* kps;
  ORBGPU_HD arith::StereoPoint operator[](int j) const { return {kps[j].x, kps[j].y, kps[j].octave}; }
};

struct FrameLevels {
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

ORBGPU_HD inline const OutHeader& header(const DeviceFrame& f, int image) {
  return *reinterpret_cast<const OutHeader*>(f.output + f.out_header[image]);
}

ORBGPU_HD inline void write_stereo_result(const DeviceFrame& f, int i, float u_right, float depth, int sad) {
  float* out = reinterpret_cast<float*>(f.output + f.out_stereo);
  out[i] = u_right;
  out[f.stereo_capacity + i] = depth;
  f.stereo_sads[i] = sad;  // -1: not recorded
}

// Stereo plans only (launch nothing for one image).
inline exec::LaunchShape stereo_match_shape(const FramePlan& plan) {
  if (plan.images != 2 || plan.stereo_capacity == 0) return {{0, 0, 0}, 0};
  return {{(plan.stereo_capacity + kMatchWarps - 1) / kMatchWarps, 1, 1}, kMatchWarps * exec::kWarpSize};
}
inline exec::LaunchShape stereo_median_shape(const FramePlan& plan) {
  if (plan.images != 2 || plan.stereo_capacity == 0) return {{0, 0, 0}, 0};
  return {{1, 1, 1}, kMedianThreads};
}

template <class Warp>
ORBGPU_KERNEL void match_left_keypoint(const Warp& w, const DeviceFrame& f, int i) {
  const arith::StereoParams p{f.params->stereo_bf, f.params->stereo_max_d, f.stereo_scales,
                              f.stereo_scales + f.nlevels};
  const FramePoints left{reinterpret_cast<const OutKeypoint*>(f.output + f.out_keypoints[0])};
  const FramePoints right{reinterpret_cast<const OutKeypoint*>(f.output + f.out_keypoints[1])};
  const auto* left_desc = reinterpret_cast<const std::uint32_t*>(f.output + f.out_descriptors[0]);
  const auto* right_desc = reinterpret_cast<const std::uint32_t*>(f.output + f.out_descriptors[1]);
  const FrameLevels levels{f.levels, f.image_arena, f.nlevels};

  const arith::StereoLeft l = arith::stereo_left(left[i], p.max_d);
  exec::Local<Warp, arith::StereoCandidate> candidate(w);
  w.each([&](int lane) {
    candidate[lane] = arith::scan_stereo_candidates(l, right, right_desc, header(f, 1).count, left_desc + 8 * i,
                                                    p.scale, lane, exec::kWarpSize);
  });
  w.butterfly(candidate, [](arith::StereoCandidate a, arith::StereoCandidate b) { return arith::better_candidate(a, b); });
  const arith::StereoCandidate best = w.shfl(candidate, 0);
  if (best.index < 0 || best.distance >= arith::kStereoThOrb) {
    exec::first_thread(w, [&] { write_stereo_result(f, i, -1.0f, -1.0f, -1); });
    return;
  }
  const arith::StereoWindow window = arith::stereo_window(l, right[best.index], levels, p.inv_scale);
  if (window.status != arith::StereoStatus::Recorded) {
    exec::first_thread(w, [&] {
      write_stereo_result(f, i, -1.0f, -1.0f, -1);
      if (window.status == arith::StereoStatus::BadInput)
        reinterpret_cast<OutHeader*>(f.output + f.out_header[0])->pad[0] = kStereoBadInput;
    });
    return;
  }
  exec::Local<Warp, int> sad(w);
  w.each([&](int lane) {
    if (lane < arith::kSadOffsets) sad[lane] = arith::stereo_window_sad(window, levels, lane - arith::kSadHalf);
  });
  int sads[arith::kSadOffsets];
  for (int k = 0; k < arith::kSadOffsets; ++k) sads[k] = w.shfl(sad, k);
  exec::first_thread(w, [&] {
    const arith::StereoResult r = arith::finish_stereo_match(l, window, sads, p);
    if (r.status == arith::StereoStatus::Recorded)
      write_stereo_result(f, i, r.u_right, r.depth, r.sad);
    else
      write_stereo_result(f, i, -1.0f, -1.0f, -1);
  });
}

template <class Block>
ORBGPU_KERNEL void stereo_match_block(const Block& b, const DeviceFrame& f) {
  if (!f.params->stereo_match) return;
  const int n = header(f, 0).count;
  b.each_warp([&](const auto& w) {
    const int i = b.block_index().x * b.warps() + w.index();
    if (i < n) match_left_keypoint(w, f, i);
  });
}

struct StereoMedianShared {
  int coarse[arith::kSadCoarseBins];
  int fine[arith::kSadFineBins];
  int recorded, rank, bin;
  float threshold;
};

template <class Block>
ORBGPU_KERNEL void stereo_median_block(const Block& b, StereoMedianShared& s, const DeviceFrame& f) {
  if (!f.params->stereo_match) return;
  const int n = header(f, 0).count;
  b.each([&](int t) {
    for (int k = t; k < arith::kSadCoarseBins; k += b.size()) s.coarse[k] = 0;
    for (int k = t; k < arith::kSadFineBins; k += b.size()) s.fine[k] = 0;
    if (t == 0) s.recorded = 0;
  });
  b.each([&](int t) {
    int mine = 0;
    for (int i = t; i < n; i += b.size()) {
      const int sad = f.stereo_sads[i];
      if (sad < 0) continue;
      exec::atomic_add(&s.coarse[arith::stereo_coarse_bin(sad)], 1);
      ++mine;
    }
    exec::atomic_add(&s.recorded, mine);
  });
  if (s.recorded == 0) return;  // nothing recorded: nothing to remove
  exec::first_thread(b, [&] {
    int r = s.recorded / 2;
    s.bin = arith::select_histogram_rank(s.coarse, arith::kSadCoarseBins, &r);
    s.rank = r;
  });
  exec::for_each_index(b, n, [&](int i) {
    const int sad = f.stereo_sads[i];
    if (sad >= 0 && arith::stereo_coarse_bin(sad) == s.bin) exec::atomic_add(&s.fine[arith::stereo_fine_bin(sad)], 1);
  });
  exec::first_thread(b, [&] {
    int r = s.rank;
    const int low = arith::select_histogram_rank(s.fine, arith::kSadFineBins, &r);
    s.threshold = arith::stereo_outlier_threshold((s.bin << arith::kSadFineBits) | low);
  });
  float* out = reinterpret_cast<float*>(f.output + f.out_stereo);
  exec::for_each_index(b, n, [&](int i) {
    const int sad = f.stereo_sads[i];
    if (sad >= 0 && arith::stereo_outlier(sad, s.threshold)) {
      out[i] = -1.0f;
      out[f.stereo_capacity + i] = -1.0f;
    }
  });
}

}  // namespace orbgpu::cuda::kernels
