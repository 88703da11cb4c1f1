#pragma once
// Real image content for the benchmarks: opencv-doc photos (as PGM), resized to a resolution.
#include <vector>

#include <opencv2/core.hpp>

namespace orbgpu::bench {

// Several distinct frames of the given size, so repeated runs do not time one cached image.
// Throws std::runtime_error when no sample image can be read (ORBGPU_BENCH_IMAGE_DIR).
const std::vector<cv::Mat>& frames(cv::Size size);

}  // namespace orbgpu::bench
