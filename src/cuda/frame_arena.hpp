#pragma once
// One frame's device memory as one arena: every buffer the kernels use is a DeviceFrame pointer
// into it, laid out from the frame plan's counts by one list (frame_arena.cpp). The same layout
// serves the GPU (one cudaMalloc) and the host executor (one vector).
#include <cstdint>
#include <vector>

#include "device_frame.hpp"
#include "frame_plan.hpp"
#include "orbgpu/extractor_config.hpp"

namespace orbgpu::cuda {

struct FrameArena {
  long long tables_bytes = 0;   // [0, tables_bytes): the tables, written once per plan
  long long image = 0;          // the image arena: FrameParams and level 0 first (the upload)
  long long output = 0;         // the output region: plan.output_bytes (the download)
  long long bytes = 0;
  std::vector<long long> offsets;  // of every buffer, in the list's order
};

FrameArena layout_frame_arena(const FramePlan& plan);

// The bytes of the table region (levels, cells, resize taps, stereo scales, BRIEF pattern).
std::vector<std::uint8_t> frame_tables(const FramePlan& plan, const FrameArena& arena);

// The kernels' view of an arena at `base` (device or host memory).
DeviceFrame bind_frame(const FramePlan& plan, const FrameArena& arena, std::uint8_t* base,
                       const ExtractorConfig& config);

// Where a bound frame's buffer lies in its arena.
inline long long arena_offset(const void* buffer, const std::uint8_t* base) {
  return static_cast<const std::uint8_t*>(buffer) - base;
}

}  // namespace orbgpu::cuda
