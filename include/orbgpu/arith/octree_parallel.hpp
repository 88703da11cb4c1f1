#pragma once
// The quadtree distribution of octree.hpp recast as data-parallel passes: the same nodes, list
// order, expansion order and selection, computed with per-keypoint and per-node steps plus
// prefix sums instead of a linked list walked by one thread. The CUDA kernel runs each step
// with one thread per element; distribute_octree_passes() below is its host twin.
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
#include "orbgpu/arith/introsort.hpp"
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

// Buffers, all caller-owned. L = octree_list_capacity(...), n = candidates.
struct PassBuffers {
  PassNode* list;            // L: the current list, in order
  PassNode* next;            // L: the list being built
  PassNode* children;        // 4 L: tentative children, 4 per split node
  int* child_position;       // 4 L: a child's position in the next list, -1 when empty
  int* position;             // L: an unsplit node's position in the next list
  int* pending_index;        // L: the node's entry in the sorted expansion list, -1 if none
  OctreeExpansion* expand;   // L: (count, x0, position in the current list)
  OctreeExpansion* pending;  // L: the sorted copy
  int* node_of;              // n: each candidate's node in the current list
  int* child_of;             // n: during a pass, the candidate's child slot, -1 if unsplit
  unsigned long long* best;  // L: selection keys
};

// Host twin of the parallel kernel; same contract as distribute_octree().
inline int distribute_octree_passes(const Candidate* cands, int n, int min_x, int max_x, int min_y,
                                    int max_y, int target, PassBuffers b, int* selected) {
  if (n <= 0) return 0;
  const int width = max_x - min_x, height = max_y - min_y;
  const int n_ini = octree_initial_nodes(width, height);
  const float hX = fdiv(static_cast<float>(width), static_cast<float>(n_ini));

  // Initial nodes (tentative, in children[]), then the non-empty ones become the list.
  for (int i = 0; i < n_ini; ++i)
    b.children[i] = PassNode{static_cast<int>(fmul(hX, static_cast<float>(i))),
                             static_cast<int>(fmul(hX, static_cast<float>(i + 1))), 0, height, 0};
  for (int c = 0; c < n; ++c) {
    const int i = iclamp(static_cast<int>(fdiv(cands[c].x, hX)), 0, n_ini - 1);
    b.child_of[c] = i;
    ++b.children[i].count;
  }
  int size = 0;
  for (int i = 0; i < n_ini; ++i) {
    b.child_position[i] = b.children[i].count > 0 ? size : -1;
    if (b.children[i].count > 0) b.list[size++] = b.children[i];
  }
  for (int c = 0; c < n; ++c) b.node_of[c] = b.child_position[b.child_of[c]];

  int n_expand = 0;
  bool finished = false;
  bool inner = false;
  while (!finished) {
    const int prev = size;
    int n_split = 0;    // entries of the split set, in split order
    int first = 0;      // inner phase: the first sorted entry that is split
    if (!inner) {
      // Every node with more than one keypoint is split; pending[] lists them in list order.
      for (int i = 0; i < size; ++i)
        if (b.list[i].count > 1) b.pending[n_split++] = OctreeExpansion{b.list[i].count, b.list[i].x0, i};
    } else {
      for (int j = 0; j < n_expand; ++j) b.pending[j] = b.expand[j];
      n_split = n_expand;
      libstdcxx_sort(b.pending, n_split, octree_detail::ExpansionLess{});
    }
    for (int i = 0; i < size; ++i) b.pending_index[i] = -1;
    for (int j = 0; j < n_split; ++j) b.pending_index[b.pending[j].node] = j;
    for (int j = 0; j < n_split; ++j)
      for (int q = 0; q < 4; ++q) b.children[4 * j + q] = pass_child(b.list[b.pending[j].node], q);
    for (int c = 0; c < n; ++c) {
      const int j = b.pending_index[b.node_of[c]];
      b.child_of[c] = -1;
      if (j < 0) continue;
      const int slot = 4 * j + pass_quadrant(cands[c], b.list[b.pending[j].node]);
      b.child_of[c] = slot;
      ++b.children[slot].count;
    }
    auto non_empty = [&](int j) {
      int k = 0;
      for (int q = 0; q < 4; ++q) k += b.children[4 * j + q].count > 0;
      return k;
    };
    // Which entries are really split. First phase: all. Inner phase: from the end (largest
    // first) until the list reaches the target.
    if (inner) {
      int s = size;
      first = 0;
      for (int j = n_split - 1; j >= 0; --j) {
        s += non_empty(j) - 1;
        if (s >= target) {
          first = j;
          break;
        }
      }
    }
    // Split order: first phase j = 0, 1, ...; inner phase j = n_split - 1 down to first. The
    // last split's children lead the next list.
    const bool ascending = !inner;
    int front = 0;
    for (int t = 0; t < n_split - first; ++t) {
      const int j = ascending ? n_split - 1 - t : first + t;  // front of the list first
      for (int q = 3; q >= 0; --q) {
        const int slot = 4 * j + q;
        b.child_position[slot] = b.children[slot].count > 0 ? front : -1;
        if (b.children[slot].count > 0) b.next[front++] = b.children[slot];
      }
    }
    int rest = front;
    for (int i = 0; i < size; ++i) {
      const int j = b.pending_index[i];
      const bool split = j >= first && j >= 0;
      b.position[i] = split ? -1 : rest;
      if (!split) b.next[rest++] = b.list[i];
    }
    n_expand = 0;
    for (int t = 0; t < n_split - first; ++t) {
      const int j = ascending ? t : n_split - 1 - t;  // split order
      for (int q = 0; q < 4; ++q) {
        const int slot = 4 * j + q;
        if (b.children[slot].count > 1)
          b.expand[n_expand++] = OctreeExpansion{b.children[slot].count, b.children[slot].x0, b.child_position[slot]};
      }
    }
    for (int c = 0; c < n; ++c) {
      const int slot = b.child_of[c];
      b.node_of[c] = (slot >= 0 && slot / 4 >= first) ? b.child_position[slot] : b.position[b.node_of[c]];
    }
    PassNode* t = b.list;
    b.list = b.next;
    b.next = t;
    size = rest;

    if (size >= target || size == prev) {
      finished = true;
    } else if (!inner && size + 3 * n_expand > target) {
      inner = true;
    }
  }

  for (int i = 0; i < size; ++i) b.best[i] = 0;
  for (int c = 0; c < n; ++c) {
    const unsigned long long key = selection_key(cands[c].response, c);
    if (key > b.best[b.node_of[c]]) b.best[b.node_of[c]] = key;
  }
  for (int i = 0; i < size; ++i) selected[i] = selection_index(b.best[i]);
  return size;
}

}  // namespace orbgpu::arith
