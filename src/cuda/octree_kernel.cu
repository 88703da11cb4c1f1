// Per level: gather the cells' survivors in ORB-SLAM3's order, then run the quadtree
// distribution (arith::distribute_octree, the same code as the host backends) on one thread.
#include <cub/block/block_scan.cuh>

#include "cuda_check.hpp"
#include "device_frame.hpp"
#include "block_sort.cuh"
#include "orbgpu/arith/octree_parallel.hpp"

namespace orbgpu::cuda {
namespace {

constexpr int kThreads = 256;

// Concatenates the cells' survivors (cells in row-major order) into the level's candidate list;
// returns the count (to every thread).
template <int Threads>
__device__ int gather_candidates(const DeviceFrame& f, const DeviceLevel& d) {
  using Scan = cub::BlockScan<int, Threads>;
  __shared__ typename Scan::TempStorage scan_storage;
  arith::Candidate* cands = f.candidates + d.candidates;
  int base = 0;
  for (int c0 = 0; c0 < d.n_cells; c0 += Threads) {
    const int c = c0 + threadIdx.x;
    const int count = c < d.n_cells ? f.cell_counts[d.first_cell + c] : 0;
    int offset, chunk_total;
    Scan(scan_storage).ExclusiveSum(count, offset, chunk_total);
    if (count > 0) {
      const arith::Candidate* src = f.slots + f.cells[d.first_cell + c].slot;
      for (int k = 0; k < count; ++k) cands[base + offset + k] = src[k];
    }
    base += chunk_total;
    __syncthreads();
  }
  return base;
}

__device__ void raise_error(const DeviceFrame& f, int image, int code) {
  atomicExch(reinterpret_cast<int*>(f.output + f.out_header[image]) + 2, code);
}

// Records a level's keypoint count, clamped to its capacity (exceeding it would be an orbgpu bug
// and is reported to the host).
__device__ int record_level_count(const DeviceFrame& f, const DeviceLevel& d, int level_index, int count) {
  if (count > d.keypoint_capacity) {
    raise_error(f, d.image, kKeypointCapacity);
    count = d.keypoint_capacity;
  }
  f.level_counts[level_index] = count;
  return count;
}

// Writes the kept candidates as level-pixel keypoints.
__device__ void emit_keypoints(const DeviceFrame& f, const DeviceLevel& d, int kept, int threads) {
  const arith::Candidate* cands = f.candidates + d.candidates;
  const float ox = static_cast<float>(d.grid.min_x), oy = static_cast<float>(d.grid.min_y);
  for (int k = threadIdx.x; k < kept; k += threads) {
    const arith::Candidate c = cands[f.selected[d.candidates + k]];
    f.keypoints[d.keypoints + k] = arith::Candidate{c.x + ox, c.y + oy, c.response};
  }
}

__global__ void octree_kernel(DeviceFrame f) {
  const int li = blockIdx.x;
  const DeviceLevel& d = f.levels[li];
  __shared__ int kept;
  const int chunk_base = gather_candidates<kThreads>(f, d);
  arith::Candidate* cands = f.candidates + d.candidates;
  if (threadIdx.x == 0) {
    const int n = chunk_base;
    int count = 0;
    if (n > 0) {
      const arith::OctreeWorkspace ws{f.nodes + d.nodes,         f.free_nodes + d.nodes,
                                      f.keys + d.candidates,     f.scratch + d.candidates,
                                      f.expand + d.expansions,   f.pending + d.expansions};
      count = arith::distribute_octree(cands, n, d.grid.min_x, d.grid.max_x, d.grid.min_y,
                                       d.grid.max_y, d.target, ws, f.selected + d.candidates);
    }
    kept = record_level_count(f, d, li, count);
  }
  __syncthreads();
  emit_keypoints(f, d, kept, kThreads);
}

// ---- the data-parallel quadtree: arith::distribute_octree_passes, one thread per element ----

constexpr int kPassThreads = 1024;
using PassScan = cub::BlockScan<int, kPassThreads>;
// Exclusive prefix sum of value(i) over i < count, calling emit(i, offset) for each i; returns
// the total to every thread.
template <class Value, class Emit>
__device__ int scan_emit(int count, typename PassScan::TempStorage& tmp, Value value, Emit emit) {
  int base = 0;
  for (int c0 = 0; c0 < count; c0 += kPassThreads) {
    const int i = c0 + threadIdx.x;
    const int v = i < count ? value(i) : 0;
    int offset, total;
    PassScan(tmp).ExclusiveSum(v, offset, total);
    if (i < count) emit(i, base + offset);
    base += total;
    __syncthreads();
  }
  return base;
}

__global__ void __launch_bounds__(kPassThreads) octree_passes_kernel(DeviceFrame f) {
  const int li = blockIdx.x;
  const DeviceLevel& d = f.levels[li];
  __shared__ typename PassScan::TempStorage tmp;
  __shared__ int s_first, s_kept;

  const int n = gather_candidates<kPassThreads>(f, d);
  const arith::Candidate* cands = f.candidates + d.candidates;
  const int L = d.pass_capacity;
  arith::PassNode* list = f.pass_nodes + d.pass_nodes;
  arith::PassNode* next = list + L;
  arith::PassNode* children = list + 2 * L;
  int* child_position = f.pass_ints + d.pass_ints;
  int* position = child_position + 4 * L;
  int* pending_index = position + L;
  arith::OctreeExpansion* expand = f.expand + d.expansions;
  arith::OctreeExpansion* pending = f.pending + d.expansions;
  int* node_of = f.keys + d.candidates;
  int* child_of = f.scratch + d.candidates;
  unsigned long long* best = f.pass_best + d.pass_best;
  const int tid = threadIdx.x;

  if (n == 0) {
    if (tid == 0) f.level_counts[li] = 0;
    return;
  }
  const int width = d.grid.max_x - d.grid.min_x, height = d.grid.max_y - d.grid.min_y;
  const int n_ini = arith::octree_initial_nodes(width, height);
  const float hX = arith::fdiv(static_cast<float>(width), static_cast<float>(n_ini));

  for (int i = tid; i < n_ini; i += kPassThreads)
    children[i] = arith::PassNode{static_cast<int>(arith::fmul(hX, static_cast<float>(i))),
                                  static_cast<int>(arith::fmul(hX, static_cast<float>(i + 1))), 0, height, 0};
  __syncthreads();
  for (int c = tid; c < n; c += kPassThreads) {
    const int i = arith::iclamp(static_cast<int>(arith::fdiv(cands[c].x, hX)), 0, n_ini - 1);
    child_of[c] = i;
    atomicAdd(&children[i].count, 1);
  }
  __syncthreads();
  int size = scan_emit(n_ini, tmp, [&](int i) { return children[i].count > 0 ? 1 : 0; },
                       [&](int i, int pos) {
                         child_position[i] = children[i].count > 0 ? pos : -1;
                         if (children[i].count > 0) list[pos] = children[i];
                       });
  for (int c = tid; c < n; c += kPassThreads) node_of[c] = child_position[child_of[c]];
  __syncthreads();

  int n_expand = 0;
  bool inner = false;
  while (true) {
    const int prev = size;
    int n_split;
    if (!inner) {
      n_split = scan_emit(size, tmp, [&](int i) { return list[i].count > 1 ? 1 : 0; },
                          [&](int i, int pos) {
                            if (list[i].count > 1) pending[pos] = arith::OctreeExpansion{list[i].count, list[i].x0, i};
                          });
    } else {
      for (int j = tid; j < n_expand; j += kPassThreads) pending[j] = expand[j];
      __syncthreads();
      // child_position and expand are rewritten later in this pass: free as sort scratch.
      block_libstdcxx_sort(pending, n_expand, child_position, expand, arith::octree_detail::ExpansionLess{});
      n_split = n_expand;
    }
    for (int i = tid; i < size; i += kPassThreads) pending_index[i] = -1;
    __syncthreads();
    for (int j = tid; j < n_split; j += kPassThreads) pending_index[pending[j].node] = j;
    for (int e = tid; e < 4 * n_split; e += kPassThreads)
      children[e] = arith::pass_child(list[pending[e / 4].node], e % 4);
    __syncthreads();
    for (int c = tid; c < n; c += kPassThreads) {
      const int j = pending_index[node_of[c]];
      int slot = -1;
      if (j >= 0) {
        slot = 4 * j + arith::pass_quadrant(cands[c], list[pending[j].node]);
        atomicAdd(&children[slot].count, 1);
      }
      child_of[c] = slot;
    }
    __syncthreads();
    auto non_empty = [&](int j) {
      int k = 0;
      for (int q = 0; q < 4; ++q) k += children[4 * j + q].count > 0;
      return k;
    };
    if (tid == 0) {
      int first = 0;
      if (inner) {
        int s = size;
        for (int j = n_split - 1; j >= 0; --j) {
          s += non_empty(j) - 1;
          if (s >= d.target) {
            first = j;
            break;
          }
        }
      }
      s_first = first;
    }
    __syncthreads();
    const int first = s_first;
    const int n_done = n_split - first;
    const bool ascending = !inner;
    const int front = scan_emit(n_done, tmp, [&](int t) { return non_empty(ascending ? n_split - 1 - t : first + t); },
                                [&](int t, int pos) {
                                  const int j = ascending ? n_split - 1 - t : first + t;
                                  for (int q = 3; q >= 0; --q) {
                                    const int slot = 4 * j + q;
                                    child_position[slot] = children[slot].count > 0 ? pos : -1;
                                    if (children[slot].count > 0) next[pos++] = children[slot];
                                  }
                                });
    const int rest = scan_emit(size, tmp,
                               [&](int i) { const int j = pending_index[i]; return (j >= 0 && j >= first) ? 0 : 1; },
                               [&](int i, int pos) {
                                 const int j = pending_index[i];
                                 const bool split = j >= 0 && j >= first;
                                 position[i] = split ? -1 : front + pos;
                                 if (!split) next[front + pos] = list[i];
                               });
    n_expand = scan_emit(n_done, tmp,
                         [&](int t) {
                           const int j = ascending ? t : n_split - 1 - t;
                           int e = 0;
                           for (int q = 0; q < 4; ++q) e += children[4 * j + q].count > 1;
                           return e;
                         },
                         [&](int t, int pos) {
                           const int j = ascending ? t : n_split - 1 - t;
                           for (int q = 0; q < 4; ++q) {
                             const int slot = 4 * j + q;
                             if (children[slot].count > 1)
                               expand[pos++] = arith::OctreeExpansion{children[slot].count, children[slot].x0, child_position[slot]};
                           }
                         });
    for (int c = tid; c < n; c += kPassThreads) {
      const int slot = child_of[c];
      node_of[c] = (slot >= 0 && slot / 4 >= first) ? child_position[slot] : position[node_of[c]];
    }
    __syncthreads();
    arith::PassNode* t = list;
    list = next;
    next = t;
    size = front + rest;
    if (size > L) {  // cannot happen (octree_list_capacity); never write past the buffers
      if (tid == 0) {
        raise_error(f, d.image, kListCapacity);
        f.level_counts[li] = 0;
      }
      return;
    }
    if (size >= d.target || size == prev) break;
    if (!inner && size + 3 * n_expand > d.target) inner = true;
  }

  for (int i = tid; i < size; i += kPassThreads) best[i] = 0;
  __syncthreads();
  for (int c = tid; c < n; c += kPassThreads) atomicMax(&best[node_of[c]], arith::selection_key(cands[c].response, c));
  __syncthreads();
  for (int i = tid; i < size; i += kPassThreads) f.selected[d.candidates + i] = arith::selection_index(best[i]);
  if (tid == 0) s_kept = record_level_count(f, d, li, size);
  __syncthreads();
  emit_keypoints(f, d, s_kept, kPassThreads);
}

}  // namespace

void launch_octree(const DeviceFrame& f, const FramePlan& plan, bool parallel, cudaStream_t stream) {
  const unsigned levels = static_cast<unsigned>(plan.levels.size());
  if (parallel)
    octree_passes_kernel<<<levels, kPassThreads, 0, stream>>>(f);
  else
    octree_kernel<<<levels, kThreads, 0, stream>>>(f);
  ORBGPU_CUDA_CHECK_LAUNCH();
}

}  // namespace orbgpu::cuda
