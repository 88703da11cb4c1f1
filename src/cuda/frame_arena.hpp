#pragma once
// One frame's device memory as one arena: every buffer at a byte offset computed from the frame
// plan. The same layout serves the GPU (one cudaMalloc) and the host executor (one vector), and
// bind_frame() turns a base address into the kernels' DeviceFrame.
#include <cstdint>
#include <vector>

#include "device_frame.hpp"
#include "frame_plan.hpp"
#include "orbgpu/extractor_config.hpp"

namespace orbgpu::cuda {

struct FrameArena {
  // The tables, written once per plan: [0, tables_bytes).
  long long levels, cells, xtaps, ytaps, stereo_scales, pattern;
  long long tables_bytes;
  // The image arena starts with the per-frame upload: FrameParams, then level 0 of each image.
  long long image;
  long long blurred, scores, slots, cell_counts, candidates, nodes, free_nodes, keys, scratch, selected;
  long long expand, pending, pass_nodes, pass_ints, pass_best, keypoints, level_counts, output_slots;
  long long stereo_sads;
  // The per-frame download: plan.output_bytes from here.
  long long output;
  long long bytes;
};

FrameArena layout_frame_arena(const FramePlan& plan);

// The bytes of the table region, to copy to the arena's start once per plan.
std::vector<std::uint8_t> frame_tables(const FramePlan& plan, const FrameArena& arena);

DeviceFrame bind_frame(const FramePlan& plan, const FrameArena& arena, std::uint8_t* base,
                       const ExtractorConfig& config);

}  // namespace orbgpu::cuda
