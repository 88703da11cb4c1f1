#pragma once
// Pointers to one frame's buffers (in its arena, frame_arena.hpp), passed by value to every
// kernel; the host executor's copy points into host memory.
#include <cstdint>

#include "frame_plan.hpp"
#include "orbgpu/arith/brief.hpp"
#include "orbgpu/arith/octree.hpp"

namespace orbgpu::cuda {

struct DeviceFrame {
  int images, nlevels, n_levels, n_cells;
  const DeviceLevel* levels;
  const DeviceCell* cells;
  const arith::ResizeXTap* xtaps;
  const arith::ResizeYTap* ytaps;
  const FrameParams* params;       // at the start of the image arena
  std::uint8_t* image_arena;
  std::uint8_t* blurred;
  std::int16_t* scores;
  arith::Candidate* slots;         // per-cell survivors
  int* cell_counts;
  arith::Candidate* candidates;    // per-level gathered candidate lists
  arith::OctreeNode* nodes;
  int* free_nodes;
  int* keys;
  int* scratch;
  int* selected;
  arith::OctreeExpansion* expand;
  arith::OctreeExpansion* pending;
  arith::PassNode* pass_nodes;     // the parallel quadtree's arenas
  int* pass_ints;
  unsigned long long* pass_best;
  arith::Candidate* keypoints;     // per-level kept keypoints, level coordinates
  int* level_counts;
  int* output_slots;
  std::uint8_t* output;
  long long out_header[kMaxImages], out_keypoints[kMaxImages], out_descriptors[kMaxImages];
  long long out_stereo;            // u_right[stereo_capacity], then depth[stereo_capacity]
  int stereo_capacity;
  int* stereo_sads;                // per left keypoint: its recorded SAD, -1 if none
  const float* stereo_scales;      // s[0 .. nlevels), then 1 / s[0 .. nlevels)
  const std::int8_t* pattern;      // arith::kBriefPattern
  int ini_threshold, min_threshold;
  arith::OffsetRounding rounding;
};

// Error codes a kernel can raise in OutHeader::pad[0] (all would be orbgpu bugs).
enum KernelError : int {
  kNoError = 0,
  kKeypointCapacity = 1,
  kCellCapacity = 2,
  kListCapacity = 3,
  kStereoBadInput = 4,  // a stereo SAD window would leave its level (not extractor output)
};

}  // namespace orbgpu::cuda
