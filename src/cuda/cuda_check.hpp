#pragma once
// Turning CUDA error codes into orbgpu::CudaError exceptions that name the failing call.
#include <cuda_runtime.h>

#include <string>

#include "orbgpu/cuda_extractor.hpp"

namespace orbgpu::cuda {

[[noreturn]] inline void throw_cuda_error(cudaError_t err, const char* call, const char* file,
                                          int line) {
  std::string msg = std::string("orbgpu: CUDA call ") + call + " failed at " + file + ":" +
                    std::to_string(line) + ": " + cudaGetErrorName(err) + " (" +
                    cudaGetErrorString(err) + ")";
  if (err == cudaErrorMemoryAllocation) msg += "; out of device memory";
  throw CudaError(msg);
}

}  // namespace orbgpu::cuda

#define ORBGPU_CUDA_CHECK(call)                                                   \
  do {                                                                            \
    const cudaError_t orbgpu_err_ = (call);                                       \
    if (orbgpu_err_ != cudaSuccess)                                               \
      ::orbgpu::cuda::throw_cuda_error(orbgpu_err_, #call, __FILE__, __LINE__);   \
  } while (0)

// After a kernel launch: launch-configuration errors surface here.
#define ORBGPU_CUDA_CHECK_LAUNCH() ORBGPU_CUDA_CHECK(cudaGetLastError())
