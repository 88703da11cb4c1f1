#pragma once
// ORB-SLAM3's quadtree keypoint distribution (DistributeOctTree), algorithm 3.5, over caller-owned
// fixed-size buffers so the same code runs on the host and inside a GPU kernel.
//
// The node list is a doubly linked list over a node pool with a free list; each node owns a
// contiguous range of the key-index array, and a split partitions that range stably into the
// four children, so children keep their parent's keypoint order.
#include "orbgpu/arith/hd.hpp"
#include "orbgpu/arith/introsort.hpp"

namespace orbgpu::arith {

// A FAST candidate in detection-area coordinates (relative to (16, 16)).
struct Candidate {
  float x, y;
  float response;
};

struct OctreeNode {
  int x0, x1, y0, y1;  // [x0, x1) x [y0, y1)
  int begin, end;      // range in the key-index array
  int prev, next;      // list links, -1 at the ends
  bool done;           // ORB-SLAM3's bNoMore: exactly one keypoint
};

// An expansion-list entry: a node with more than one keypoint, keyed by (count, x0).
struct OctreeExpansion {
  int count, x0;
  int node;
};

struct OctreeWorkspace {
  OctreeNode* nodes;          // pool of octree_node_capacity(n, initial nodes) entries
  int* free_nodes;            // same capacity
  int* keys;                  // n entries
  int* scratch;               // n entries
  OctreeExpansion* expand;    // n/2 + 1 entries
  OctreeExpansion* pending;   // n/2 + 1 entries
};

// Every live node holds at least one keypoint and a split needs four free slots first.
ORBGPU_HD inline int octree_node_capacity(int n_candidates, int initial_nodes) {
  return n_candidates + initial_nodes + 8;
}
ORBGPU_HD inline int octree_expansion_capacity(int n_candidates) { return n_candidates / 2 + 1; }

// ORB-SLAM3 computes round(width / height) initial nodes and divides by zero (or indexes an
// empty vector) when that is 0, i.e. for levels more than twice as high as wide; orbgpu uses
// one initial node there.
ORBGPU_HD inline int octree_initial_nodes(int width, int height) {
  const int n = static_cast<int>(roundf(fdiv(static_cast<float>(width), static_cast<float>(height))));
  return n < 1 ? 1 : n;
}

// A split node's midlines: children are [x0, mx) / [mx, x1) by [y0, my) / [my, y1).
struct OctreeMidlines {
  int hx, hy;
};
ORBGPU_HD inline OctreeMidlines octree_midlines(int x0, int x1, int y0, int y1) {
  return {static_cast<int>(ceilf(fdiv(static_cast<float>(x1 - x0), 2.f))),
          static_cast<int>(ceilf(fdiv(static_cast<float>(y1 - y0), 2.f)))};
}
// Child of a keypoint: 0 = c1 (upper left), 1 = c2 (upper right), 2 = c3 (lower left),
// 3 = c4 (lower right); the midlines compare as floats.
ORBGPU_HD inline int octree_quadrant(const Candidate& c, int x0, int y0, OctreeMidlines m) {
  return (c.x < static_cast<float>(x0 + m.hx) ? 0 : 1) + (c.y < static_cast<float>(y0 + m.hy) ? 0 : 2);
}
struct OctreeRect {
  int x0, x1, y0, y1;
};
ORBGPU_HD inline OctreeRect octree_child_rect(int x0, int x1, int y0, int y1, OctreeMidlines m, int q) {
  const int mx = x0 + m.hx, my = y0 + m.hy;
  return OctreeRect{(q & 1) ? mx : x0, (q & 1) ? x1 : mx, (q & 2) ? my : y0, (q & 2) ? y1 : my};
}

namespace octree_detail {

struct NodeList {
  OctreeWorkspace ws;
  int head = -1;
  int size = 0;
  int free_top = 0;

  ORBGPU_HD int allocate() { return ws.free_nodes[--free_top]; }
  ORBGPU_HD void push_front(int id) {
    OctreeNode& n = ws.nodes[id];
    n.prev = -1;
    n.next = head;
    if (head >= 0) ws.nodes[head].prev = id;
    head = id;
    ++size;
  }
  ORBGPU_HD void push_back_after(int tail, int id) {
    OctreeNode& n = ws.nodes[id];
    n.prev = tail;
    n.next = -1;
    if (tail >= 0) ws.nodes[tail].next = id;
    else head = id;
    ++size;
  }
  // Unlinks and frees the node; returns the node that followed it.
  ORBGPU_HD int erase(int id) {
    const OctreeNode& n = ws.nodes[id];
    const int next = n.next;
    if (n.prev >= 0) ws.nodes[n.prev].next = next;
    else head = next;
    if (next >= 0) ws.nodes[next].prev = n.prev;
    --size;
    ws.free_nodes[free_top++] = id;
    return next;
  }
};

struct ExpansionLess {
  ORBGPU_HD bool operator()(const OctreeExpansion& a, const OctreeExpansion& b) const {
    return a.count < b.count || (a.count == b.count && a.x0 < b.x0);
  }
};

// Splits node `id` into four quadrants, inserts the non-empty children at the front of the
// list in order c1, c2, c3, c4 (so they read c4 c3 c2 c1), appends those with more than one
// keypoint to `expand`, and erases the parent. Returns the node that followed the parent.
ORBGPU_HD inline int split_node(NodeList& list, const Candidate* cands, int id,
                                OctreeExpansion* expand, int& n_expand) {
  const OctreeNode parent = list.ws.nodes[id];
  const OctreeMidlines m = octree_midlines(parent.x0, parent.x1, parent.y0, parent.y1);

  int count[4] = {0, 0, 0, 0};
  int* keys = list.ws.keys;
  for (int k = parent.begin; k < parent.end; ++k)
    ++count[octree_quadrant(cands[keys[k]], parent.x0, parent.y0, m)];
  int start[4];
  start[0] = parent.begin;
  for (int c = 1; c < 4; ++c) start[c] = start[c - 1] + count[c - 1];
  int fill[4] = {start[0], start[1], start[2], start[3]};
  for (int k = parent.begin; k < parent.end; ++k)
    list.ws.scratch[fill[octree_quadrant(cands[keys[k]], parent.x0, parent.y0, m)]++] = keys[k];
  for (int k = parent.begin; k < parent.end; ++k) keys[k] = list.ws.scratch[k];

  const int next = list.erase(id);
  for (int c = 0; c < 4; ++c) {
    if (count[c] == 0) continue;
    const int child = list.allocate();
    OctreeNode& n = list.ws.nodes[child];
    const OctreeRect r = octree_child_rect(parent.x0, parent.x1, parent.y0, parent.y1, m, c);
    n.x0 = r.x0;
    n.x1 = r.x1;
    n.y0 = r.y0;
    n.y1 = r.y1;
    n.begin = start[c];
    n.end = start[c] + count[c];
    n.done = count[c] == 1;
    list.push_front(child);
    if (count[c] > 1) expand[n_expand++] = OctreeExpansion{count[c], n.x0, child};
  }
  return next;
}

}  // namespace octree_detail

// Distributes n candidates of one level over the area [min_x, max_x) x [min_y, max_y) and
// keeps about `target` of them, one per leaf: the greatest response of each node, the first
// one on ties. Writes the indices of the kept candidates, in node-list order, to `selected`
// (room for n) and returns how many were kept.
ORBGPU_HD inline int distribute_octree(const Candidate* cands, int n, int min_x, int max_x,
                                       int min_y, int max_y, int target, OctreeWorkspace ws,
                                       int* selected) {
  namespace d = octree_detail;
  if (n <= 0) return 0;
  const int width = max_x - min_x;
  const int height = max_y - min_y;
  const int n_ini = octree_initial_nodes(width, height);
  const float hX = fdiv(static_cast<float>(width), static_cast<float>(n_ini));

  d::NodeList list{ws};
  const int capacity = octree_node_capacity(n, n_ini);
  for (int i = 0; i < capacity; ++i) ws.free_nodes[i] = capacity - 1 - i;
  list.free_top = capacity;

  // Initial nodes: candidates go to node trunc(x / hX) (a division, not a bounds test).
  // Count per node first, then lay the key ranges out in node order, keeping candidate order.
  // The free list hands out ids 0, 1, 2, ... first, so initial node i has id i.
  for (int i = 0; i < n_ini; ++i) {
    const int id = list.allocate();
    OctreeNode& node = ws.nodes[id];
    node.x0 = static_cast<int>(fmul(hX, static_cast<float>(i)));
    node.x1 = static_cast<int>(fmul(hX, static_cast<float>(i + 1)));
    node.y0 = 0;
    node.y1 = height;
    node.begin = 0;
    node.end = 0;  // used as a counter below
    node.done = false;
  }
  for (int k = 0; k < n; ++k) {
    const int i = iclamp(static_cast<int>(fdiv(cands[k].x, hX)), 0, n_ini - 1);
    ++ws.nodes[i].end;
  }
  int offset = 0;
  for (int i = 0; i < n_ini; ++i) {
    OctreeNode& node = ws.nodes[i];
    const int count = node.end;
    node.begin = offset;
    node.end = offset;  // advanced while filling
    offset += count;
  }
  for (int k = 0; k < n; ++k) {
    const int i = iclamp(static_cast<int>(fdiv(cands[k].x, hX)), 0, n_ini - 1);
    ws.keys[ws.nodes[i].end++] = k;
  }
  int tail = -1;
  for (int i = 0; i < n_ini; ++i) {
    const int id = i;
    OctreeNode& node = ws.nodes[id];
    const int count = node.end - node.begin;
    if (count == 0) {
      ws.free_nodes[list.free_top++] = id;
      continue;
    }
    node.done = count == 1;
    list.push_back_after(tail, id);
    tail = id;
  }

  int n_expand = 0;
  bool finished = false;
  while (!finished) {
    int prev_size = list.size;
    n_expand = 0;
    for (int cur = list.head; cur >= 0;) {
      if (ws.nodes[cur].done) {
        cur = ws.nodes[cur].next;
      } else {
        cur = d::split_node(list, cands, cur, ws.expand, n_expand);
      }
    }
    if (list.size >= target || list.size == prev_size) {
      finished = true;
    } else if (list.size + n_expand * 3 > target) {
      while (!finished) {
        prev_size = list.size;
        const int n_pending = n_expand;
        for (int j = 0; j < n_pending; ++j) ws.pending[j] = ws.expand[j];
        n_expand = 0;
        libstdcxx_sort(ws.pending, n_pending, d::ExpansionLess{});
        for (int j = n_pending - 1; j >= 0; --j) {
          d::split_node(list, cands, ws.pending[j].node, ws.expand, n_expand);
          if (list.size >= target) break;
        }
        if (list.size >= target || list.size == prev_size) finished = true;
      }
    }
  }

  int kept = 0;
  for (int cur = list.head; cur >= 0; cur = ws.nodes[cur].next) {
    const OctreeNode& node = ws.nodes[cur];
    int best = ws.keys[node.begin];
    float best_response = cands[best].response;
    for (int k = node.begin + 1; k < node.end; ++k) {
      const int idx = ws.keys[k];
      if (cands[idx].response > best_response) {
        best = idx;
        best_response = cands[idx].response;
      }
    }
    selected[kept++] = best;
  }
  return kept;
}

}  // namespace orbgpu::arith
