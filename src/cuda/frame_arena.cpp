#include "frame_arena.hpp"

#include <cstring>

#include "orbgpu/arith/brief_pattern.hpp"

namespace orbgpu::cuda {
namespace {

// Offsets are 256-byte aligned: enough for every element type and for coalesced access.
class ArenaCursor {
 public:
  template <class T>
  long long take(long long count) {
    const long long at = offset_;
    offset_ = (offset_ + (count > 0 ? count : 1) * static_cast<long long>(sizeof(T)) + 255) / 256 * 256;
    return at;
  }
  long long offset() const { return offset_; }

 private:
  long long offset_ = 0;
};

template <class T>
void put(std::vector<std::uint8_t>& bytes, long long offset, const std::vector<T>& values) {
  if (!values.empty()) std::memcpy(bytes.data() + offset, values.data(), values.size() * sizeof(T));
}

template <class T>
T* at(std::uint8_t* base, long long offset) {
  return reinterpret_cast<T*>(base + offset);
}

}  // namespace

FrameArena layout_frame_arena(const FramePlan& p) {
  FrameArena a{};
  ArenaCursor c;
  a.levels = c.take<DeviceLevel>(static_cast<long long>(p.levels.size()));
  a.cells = c.take<DeviceCell>(static_cast<long long>(p.cells.size()));
  a.xtaps = c.take<arith::ResizeXTap>(static_cast<long long>(p.xtaps.size()));
  a.ytaps = c.take<arith::ResizeYTap>(static_cast<long long>(p.ytaps.size()));
  a.stereo_scales = c.take<float>(static_cast<long long>(p.stereo_scales.size()));
  a.pattern = c.take<std::int8_t>(sizeof(arith::kBriefPattern));
  a.tables_bytes = c.offset();
  a.image = c.take<std::uint8_t>(p.image_bytes);
  a.blurred = c.take<std::uint8_t>(p.blurred_bytes);
  a.scores = c.take<std::int16_t>(p.score_count);
  a.slots = c.take<arith::Candidate>(p.candidate_count);
  a.cell_counts = c.take<int>(static_cast<long long>(p.cells.size()));
  a.candidates = c.take<arith::Candidate>(p.candidate_count);
  a.nodes = c.take<arith::OctreeNode>(p.node_count);
  a.free_nodes = c.take<int>(p.node_count);
  a.keys = c.take<int>(p.candidate_count);
  a.scratch = c.take<int>(p.candidate_count);
  a.selected = c.take<int>(p.candidate_count);
  a.expand = c.take<arith::OctreeExpansion>(p.expansion_count);
  a.pending = c.take<arith::OctreeExpansion>(p.expansion_count);
  a.pass_nodes = c.take<arith::PassNode>(p.pass_node_count);
  a.pass_ints = c.take<int>(p.pass_int_count);
  a.pass_best = c.take<unsigned long long>(p.pass_best_count);
  a.keypoints = c.take<arith::Candidate>(p.keypoint_count);
  a.level_counts = c.take<int>(static_cast<long long>(p.levels.size()));
  a.output_slots = c.take<int>(p.keypoint_count);
  a.stereo_sads = c.take<int>(p.stereo_capacity);
  a.output = c.take<std::uint8_t>(p.output_bytes);
  a.bytes = c.offset();
  return a;
}

std::vector<std::uint8_t> frame_tables(const FramePlan& p, const FrameArena& a) {
  std::vector<std::uint8_t> bytes(static_cast<size_t>(a.tables_bytes));
  put(bytes, a.levels, p.levels);
  put(bytes, a.cells, p.cells);
  put(bytes, a.xtaps, p.xtaps);
  put(bytes, a.ytaps, p.ytaps);
  put(bytes, a.stereo_scales, p.stereo_scales);
  std::memcpy(bytes.data() + a.pattern, arith::kBriefPattern, sizeof(arith::kBriefPattern));
  return bytes;
}

DeviceFrame bind_frame(const FramePlan& p, const FrameArena& a, std::uint8_t* base, const ExtractorConfig& config) {
  DeviceFrame f{};
  f.images = p.images;
  f.nlevels = p.nlevels;
  f.n_levels = static_cast<int>(p.levels.size());
  f.n_cells = static_cast<int>(p.cells.size());
  f.levels = at<const DeviceLevel>(base, a.levels);
  f.cells = at<const DeviceCell>(base, a.cells);
  f.xtaps = at<const arith::ResizeXTap>(base, a.xtaps);
  f.ytaps = at<const arith::ResizeYTap>(base, a.ytaps);
  f.stereo_scales = at<const float>(base, a.stereo_scales);
  f.pattern = at<const std::int8_t>(base, a.pattern);
  f.params = at<const FrameParams>(base, a.image);
  f.image_arena = base + a.image;
  f.blurred = base + a.blurred;
  f.scores = at<std::int16_t>(base, a.scores);
  f.slots = at<arith::Candidate>(base, a.slots);
  f.cell_counts = at<int>(base, a.cell_counts);
  f.candidates = at<arith::Candidate>(base, a.candidates);
  f.nodes = at<arith::OctreeNode>(base, a.nodes);
  f.free_nodes = at<int>(base, a.free_nodes);
  f.keys = at<int>(base, a.keys);
  f.scratch = at<int>(base, a.scratch);
  f.selected = at<int>(base, a.selected);
  f.expand = at<arith::OctreeExpansion>(base, a.expand);
  f.pending = at<arith::OctreeExpansion>(base, a.pending);
  f.pass_nodes = at<arith::PassNode>(base, a.pass_nodes);
  f.pass_ints = at<int>(base, a.pass_ints);
  f.pass_best = at<unsigned long long>(base, a.pass_best);
  f.keypoints = at<arith::Candidate>(base, a.keypoints);
  f.level_counts = at<int>(base, a.level_counts);
  f.output_slots = at<int>(base, a.output_slots);
  f.stereo_sads = at<int>(base, a.stereo_sads);
  f.output = base + a.output;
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
