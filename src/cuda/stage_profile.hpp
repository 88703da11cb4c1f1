#pragma once
// Instrumentation of the Cuda pipeline for benchmarks and tests (not part of the public API):
// per-stage device times, and the intermediate buffers of the last frame.
#include <string>
#include <utility>
#include <vector>

#include "orbgpu/cuda_extractor.hpp"
#include "pipeline_snapshot.hpp"

namespace orbgpu {

// Device times of one frame's stages, measured with CUDA events around each stage of the
// pipeline launched without the graph. A stereo pair with a calibration includes the matching.
std::vector<std::pair<std::string, float>> profile_stages(
    CudaExtractor& ex, const std::vector<cv::Mat>& images, const std::vector<LappingArea>& laps,
    const StereoCalibration* calibration = nullptr);

// The last frame's intermediate results.
PipelineSnapshot snapshot_pipeline(const CudaExtractor& ex);

}  // namespace orbgpu
