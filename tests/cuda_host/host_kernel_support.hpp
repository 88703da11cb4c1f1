#pragma once
// Shared by the host-executor tests: the pipeline variants every kernel runs under.
#include <ostream>
#include <string>

#include "cuda/host_kernel_pipeline.hpp"

namespace orbgpu::test {

struct KernelRun {
  cuda::exec::ThreadOrder order;
  bool parallel_octree;
  std::string name;
};

// Forward order with the parallel quadtree (what the GPU runs), the same backwards (a result
// that depends on thread scheduling differs), and the sequential quadtree kernel.
inline const KernelRun kForward{cuda::exec::ThreadOrder::Forward, true, "forward"};
inline const KernelRun kReverse{cuda::exec::ThreadOrder::Reverse, true, "reverse"};
inline const KernelRun kSequentialOctree{cuda::exec::ThreadOrder::Forward, false, "sequential_octree"};

inline void PrintTo(const KernelRun& run, std::ostream* os) { *os << run.name; }

inline cuda::HostKernelPipeline make_pipeline(const ExtractorConfig& config, const KernelRun& run) {
  return cuda::HostKernelPipeline(config, run.order, run.parallel_octree);
}

}  // namespace orbgpu::test
