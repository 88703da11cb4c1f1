#pragma once
#include <memory>

#include "../common/stage_primitives.hpp"

namespace orbgpu {

// The primitives on orbgpu's host/device arithmetic (include/orbgpu/arith): no OpenCV image
// processing, identical bits on every CPU, and the very functions the CUDA kernels call.
std::unique_ptr<StagePrimitives> make_portable_primitives();

}  // namespace orbgpu
