#pragma once
// Runs the shared arithmetic of include/orbgpu/arith inside kernels, so the tests can compare
// device results with the same functions on the host. Compiling arith_on_device.cu also checks
// that every header builds under nvcc.
#include <vector>

#include "orbgpu/arith/brief.hpp"
#include "orbgpu/arith/octree.hpp"
#include "orbgpu/arith/resize.hpp"
#include "orbgpu/arith/sincos.hpp"

namespace orbgpu::test {

std::vector<float> device_fast_atan2(const std::vector<float>& y, const std::vector<float>& x);
std::vector<arith::SinCos> device_sincos(const std::vector<float>& radians);
std::vector<float> device_degrees_to_radians(const std::vector<float>& degrees);
// For each angle: the 512 rotated offsets (row, col) of the BRIEF pattern.
std::vector<arith::RotatedOffset> device_rotated_pattern(const std::vector<float>& cos_a,
                                                         const std::vector<float>& sin_a,
                                                         arith::OffsetRounding rounding);
// fast_score() of every pixel with a full ring (others 0), in variant `v` (0 = the header's;
// 1.. = alternative formulations kept to pin down a miscompilation seen on sm_90).
std::vector<int> device_fast_scores(const std::vector<std::uint8_t>& image, int w, int h, int variant);
std::vector<arith::ResizeXTap> device_resize_x_taps(int src_w, int dst_w);
std::vector<arith::ResizeYTap> device_resize_y_taps(int src_h, int dst_h);
// The quadtree kernel's block sort (cuda/kernels/block_sort.hpp) on each array offsets[k] .. offsets[k+1].
std::vector<arith::OctreeExpansion> device_block_sort(const std::vector<arith::OctreeExpansion>& items,
                                                     const std::vector<int>& offsets);

}  // namespace orbgpu::test
