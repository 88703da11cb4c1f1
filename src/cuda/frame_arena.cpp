#include "frame_arena.hpp"

#include <cstring>
#include <type_traits>

#include "orbgpu/arith/brief_pattern.hpp"

namespace orbgpu::cuda {
namespace {

template <class Member>
struct Pointee;
template <class T>
struct Pointee<T* DeviceFrame::*> {
  using type = T;
};

// Every buffer of a frame's arena, in arena order: the DeviceFrame member that points to it and
// its element count. The tables (the buffers the kernels only read) come first. The only place a
// buffer is listed.
template <class Visit>
void visit_buffers(const FramePlan& p, Visit&& visit) {
  visit(&DeviceFrame::levels, static_cast<long long>(p.levels.size()));
  visit(&DeviceFrame::cells, static_cast<long long>(p.cells.size()));
  visit(&DeviceFrame::xtaps, static_cast<long long>(p.xtaps.size()));
  visit(&DeviceFrame::ytaps, static_cast<long long>(p.ytaps.size()));
  visit(&DeviceFrame::stereo_scales, static_cast<long long>(p.stereo_scales.size()));
  visit(&DeviceFrame::pattern, static_cast<long long>(sizeof(arith::kBriefPattern)));
  visit(&DeviceFrame::image_arena, p.image_bytes);
  visit(&DeviceFrame::blurred, p.blurred_bytes);
  visit(&DeviceFrame::scores, p.score_count);
  visit(&DeviceFrame::slots, p.candidate_count);
  visit(&DeviceFrame::cell_counts, static_cast<long long>(p.cells.size()));
  visit(&DeviceFrame::candidates, p.candidate_count);
  visit(&DeviceFrame::nodes, p.node_count);
  visit(&DeviceFrame::free_nodes, p.node_count);
  visit(&DeviceFrame::keys, p.candidate_count);
  visit(&DeviceFrame::scratch, p.candidate_count);
  visit(&DeviceFrame::selected, p.candidate_count);
  visit(&DeviceFrame::expand, p.expansion_count);
  visit(&DeviceFrame::pending, p.expansion_count);
  visit(&DeviceFrame::pass_nodes, p.pass_node_count);
  visit(&DeviceFrame::pass_ints, p.pass_int_count);
  visit(&DeviceFrame::pass_best, p.pass_best_count);
  visit(&DeviceFrame::keypoints, p.keypoint_count);
  visit(&DeviceFrame::level_counts, static_cast<long long>(p.levels.size()));
  visit(&DeviceFrame::output_slots, p.keypoint_count);
  visit(&DeviceFrame::stereo_sads, p.stereo_capacity);
  visit(&DeviceFrame::output, p.output_bytes);
}

template <class T>
void put(std::vector<std::uint8_t>& bytes, long long at, const std::vector<T>& values) {
  if (!values.empty()) std::memcpy(bytes.data() + at, values.data(), values.size() * sizeof(T));
}

}  // namespace

FrameArena layout_frame_arena(const FramePlan& p) {
  FrameArena a;
  long long cursor = 0;
  visit_buffers(p, [&](auto member, long long count) {
    using T = typename Pointee<decltype(member)>::type;
    if constexpr (std::is_same_v<decltype(member), std::uint8_t* DeviceFrame::*>) {
      if (member == &DeviceFrame::image_arena) a.image = cursor;
      if (member == &DeviceFrame::output) a.output = cursor;
    }
    a.offsets.push_back(cursor);
    // 256-byte aligned: enough for every element type and for coalesced access.
    cursor = (cursor + (count > 0 ? count : 1) * static_cast<long long>(sizeof(T)) + 255) / 256 * 256;
    if constexpr (std::is_const_v<T>) a.tables_bytes = cursor;  // the kernels never write a table
  });
  a.bytes = cursor;
  return a;
}

std::vector<std::uint8_t> frame_tables(const FramePlan& p, const FrameArena& a) {
  std::vector<std::uint8_t> bytes(static_cast<size_t>(a.tables_bytes));
  size_t k = 0;
  visit_buffers(p, [&](auto member, long long) {
    using M = decltype(member);
    const long long at = a.offsets[k++];
    if constexpr (std::is_same_v<M, const DeviceLevel* DeviceFrame::*>) put(bytes, at, p.levels);
    if constexpr (std::is_same_v<M, const DeviceCell* DeviceFrame::*>) put(bytes, at, p.cells);
    if constexpr (std::is_same_v<M, const arith::ResizeXTap* DeviceFrame::*>) put(bytes, at, p.xtaps);
    if constexpr (std::is_same_v<M, const arith::ResizeYTap* DeviceFrame::*>) put(bytes, at, p.ytaps);
    if constexpr (std::is_same_v<M, const float* DeviceFrame::*>) put(bytes, at, p.stereo_scales);
    if constexpr (std::is_same_v<M, const std::int8_t* DeviceFrame::*>)
      std::memcpy(bytes.data() + at, arith::kBriefPattern, sizeof(arith::kBriefPattern));
  });
  return bytes;
}

DeviceFrame bind_frame(const FramePlan& p, const FrameArena& a, std::uint8_t* base, const ExtractorConfig& config) {
  DeviceFrame f{};
  size_t k = 0;
  visit_buffers(p, [&](auto member, long long) {
    using T = typename Pointee<decltype(member)>::type;
    f.*member = reinterpret_cast<T*>(base + a.offsets[k++]);
  });
  f.params = reinterpret_cast<const FrameParams*>(f.image_arena);
  f.images = p.images;
  f.nlevels = p.nlevels;
  f.n_levels = static_cast<int>(p.levels.size());
  f.n_cells = static_cast<int>(p.cells.size());
  f.out_stereo = p.out_stereo;
  f.stereo_capacity = p.stereo_capacity;
  for (int i = 0; i < p.images; ++i) {
    f.out_header[i] = p.out_header[i];
    f.out_keypoints[i] = p.out_keypoints[i];
    f.out_descriptors[i] = p.out_descriptors[i];
  }
  f.ini_threshold = config.ini_th_fast;
  f.min_threshold = config.min_th_fast;
  f.rounding = config.rounding == DescriptorRounding::Fused ? arith::OffsetRounding::Fused
                                                            : arith::OffsetRounding::Separate;
  return f;
}

}  // namespace orbgpu::cuda
