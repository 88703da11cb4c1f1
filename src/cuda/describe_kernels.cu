// The output-order and descriptor kernels: kernels/describe.hpp run by the device executor.
#include "cuda_check.hpp"
#include "exec/device_executor.cuh"
#include "kernels/describe.hpp"
#include "launchers.hpp"

namespace orbgpu::cuda {
namespace {

__global__ void __launch_bounds__(kernels::kSlotThreads) output_slots_kernel(DeviceFrame f) {
  kernels::output_slots_block(exec::DeviceBlock{}, f);
}
__global__ void describe_kernel(DeviceFrame f, int total_slots) {
  kernels::describe_block(exec::DeviceBlock{}, f, total_slots);
}

}  // namespace

void launch_output_slots(const DeviceFrame& f, const FramePlan& plan, cudaStream_t stream) {
  const exec::LaunchShape s = kernels::output_slots_shape(plan);
  output_slots_kernel<<<s.grid.x, s.threads, 0, stream>>>(f);
  ORBGPU_CUDA_CHECK_LAUNCH();
}

void launch_describe(const DeviceFrame& f, const FramePlan& plan, cudaStream_t stream) {
  const exec::LaunchShape s = kernels::describe_shape(plan);
  if (s.blocks() == 0) return;
  describe_kernel<<<s.grid.x, s.threads, 0, stream>>>(f, plan.keypoint_count);
  ORBGPU_CUDA_CHECK_LAUNCH();
}

}  // namespace orbgpu::cuda
