// The quadtree kernels: kernels/octree.hpp run by the device executor.
#include "cuda_check.hpp"
#include "exec/device_executor.cuh"
#include "kernels/octree.hpp"
#include "launchers.hpp"

namespace orbgpu::cuda {
namespace {

__global__ void __launch_bounds__(kernels::kOctreeThreads) octree_kernel(DeviceFrame f) {
  __shared__ kernels::OctreeShared shared;
  kernels::octree_block(exec::DeviceBlock{}, shared, f);
}

__global__ void __launch_bounds__(kernels::kPassThreads) octree_passes_kernel(DeviceFrame f) {
  __shared__ kernels::OctreePassShared shared;
  kernels::octree_passes_block(exec::DeviceBlock{}, shared, f);
}

}  // namespace

void launch_octree(const DeviceFrame& f, const FramePlan& plan, bool parallel, cudaStream_t stream) {
  const exec::LaunchShape s = kernels::octree_shape(plan, parallel);
  if (parallel)
    octree_passes_kernel<<<s.grid.x, s.threads, 0, stream>>>(f);
  else
    octree_kernel<<<s.grid.x, s.threads, 0, stream>>>(f);
  ORBGPU_CUDA_CHECK_LAUNCH();
}

}  // namespace orbgpu::cuda
