#pragma once
// The quadtree distribution of octree.hpp recast as data-parallel passes: the same nodes, list
// order, expansion order and selection, computed with per-keypoint and per-node steps plus
// prefix sums instead of a linked list walked by one thread. The kernel body that runs each
// step with one thread per element is src/cuda/kernels/octree.hpp (octree_passes_block); these
// are the steps it shares.
//
// Why this equals the sequential algorithm:
// * A pass splits nodes in list order and pushes each split's children (c1..c4) to the front,
//   so the new list is: the children of the last split (c4, c3, c2, c1), ..., the children of
//   the first split, then the unsplit nodes in their old order. Every position is a prefix sum.
// * Keypoints of a node stay in candidate order (the initial nodes take candidates in order and
//   splits keep the order), so "the first keypoint with the greatest response" is the one with
//   the greatest (response, -index): a reduction that does not need the key lists at all.
// * In the inner phase the sequential loop splits sorted entries from the end until the list
//   reaches N; the number of splits follows from each entry's child count alone.
#include <cstdint>

#include "orbgpu/arith/hd.hpp"
#include "orbgpu/arith/octree.hpp"

namespace orbgpu::arith {

// A node of the current list; a node is done (never split again) when count == 1.
struct PassNode {
  int x0, x1, y0, y1;
  int count;
};

// The most nodes the list can hold at any time: after the first pass at most 4 * initial nodes,
// later at most N + 2 (a full pass runs only when it cannot exceed N), and never more than the
// candidates.
ORBGPU_HD inline int octree_list_capacity(int n_candidates, int initial_nodes, int target) {
  const int bound = (target + 2 > 4 * initial_nodes ? target + 2 : 4 * initial_nodes) + 4;
  return (n_candidates < bound ? n_candidates : bound) + initial_nodes + 4;
}

ORBGPU_HD inline PassNode pass_child(const PassNode& parent, int q) {
  const OctreeRect r = octree_child_rect(parent.x0, parent.x1, parent.y0, parent.y1,
                                         octree_midlines(parent.x0, parent.x1, parent.y0, parent.y1), q);
  return PassNode{r.x0, r.x1, r.y0, r.y1, 0};
}
ORBGPU_HD inline int pass_quadrant(const Candidate& c, const PassNode& parent) {
  return octree_quadrant(c, parent.x0, parent.y0,
                         octree_midlines(parent.x0, parent.x1, parent.y0, parent.y1));
}

// The selection key: greater response first, then the lower candidate index.
ORBGPU_HD inline std::uint32_t ordered_float_bits(float v) {
  const std::uint32_t b = float_to_bits(v);
  return (b & 0x80000000u) ? ~b : (b | 0x80000000u);
}
ORBGPU_HD inline unsigned long long selection_key(float response, int index) {
  return (static_cast<unsigned long long>(ordered_float_bits(response)) << 32) |
         static_cast<unsigned long long>(0xffffffffu - static_cast<std::uint32_t>(index));
}
ORBGPU_HD inline int selection_index(unsigned long long key) {
  return static_cast<int>(0xffffffffu - static_cast<std::uint32_t>(key & 0xffffffffull));
}

}  // namespace orbgpu::arith
