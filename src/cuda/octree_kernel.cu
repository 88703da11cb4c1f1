// Per level: gather the cells' survivors in ORB-SLAM3's order, then run the quadtree
// distribution (arith::distribute_octree, the same code as the host backends) on one thread.
#include <cub/block/block_scan.cuh>

#include "cuda_check.hpp"
#include "device_frame.hpp"

namespace orbgpu::cuda {
namespace {

constexpr int kThreads = 256;

__global__ void octree_kernel(DeviceFrame f) {
  const int li = blockIdx.x;
  const DeviceLevel& d = f.levels[li];
  using Scan = cub::BlockScan<int, kThreads>;
  __shared__ typename Scan::TempStorage scan_storage;
  __shared__ int chunk_base;
  __shared__ int kept;
  if (threadIdx.x == 0) chunk_base = 0;
  __syncthreads();

  // Concatenate the cells' lists, cells in row-major order.
  arith::Candidate* cands = f.candidates + d.candidates;
  for (int c0 = 0; c0 < d.n_cells; c0 += kThreads) {
    const int c = c0 + threadIdx.x;
    const int count = c < d.n_cells ? f.cell_counts[d.first_cell + c] : 0;
    int offset, chunk_total;
    Scan(scan_storage).ExclusiveSum(count, offset, chunk_total);
    const int base = chunk_base;
    if (count > 0) {
      const arith::Candidate* src = f.slots + f.cells[d.first_cell + c].slot;
      for (int k = 0; k < count; ++k) cands[base + offset + k] = src[k];
    }
    __syncthreads();
    if (threadIdx.x == 0) chunk_base += chunk_total;
    __syncthreads();
  }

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
    if (count > d.keypoint_capacity) {
      atomicExch(reinterpret_cast<int*>(f.output + f.out_header[d.image]) + 2, kKeypointCapacity);
      count = d.keypoint_capacity;
    }
    kept = count;
    f.level_counts[li] = count;
  }
  __syncthreads();
  const float ox = static_cast<float>(d.grid.min_x), oy = static_cast<float>(d.grid.min_y);
  for (int k = threadIdx.x; k < kept; k += kThreads) {
    const arith::Candidate c = cands[f.selected[d.candidates + k]];
    f.keypoints[d.keypoints + k] = arith::Candidate{c.x + ox, c.y + oy, c.response};
  }
}

}  // namespace

void launch_octree(const DeviceFrame& f, const FramePlan& plan, cudaStream_t stream) {
  octree_kernel<<<static_cast<unsigned>(plan.levels.size()), kThreads, 0, stream>>>(f);
  ORBGPU_CUDA_CHECK_LAUNCH();
}

}  // namespace orbgpu::cuda
