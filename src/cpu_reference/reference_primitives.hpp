#pragma once
#include <memory>

#include "../common/stage_primitives.hpp"

namespace orbgpu {

// The primitives ORB-SLAM3 calls, from OpenCV itself (and glibc's sincosf).
std::unique_ptr<StagePrimitives> make_reference_primitives();

}  // namespace orbgpu
