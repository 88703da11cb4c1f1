#pragma once
// Checks the Cuda pipeline's intermediate results (from the GPU or the host executor) stage by
// stage against the same stages computed by the host code, so a mismatch names the first stage
// that differs: pyramid, FAST scores, cell candidates, quadtree output.
#include <vector>

#include <opencv2/core.hpp>

#include "cuda/pipeline_snapshot.hpp"
#include "orbgpu/extractor_config.hpp"

namespace orbgpu::test {

// Records gtest failures; `pyramid` is the pipeline's padded pyramid of the image.
void expect_stages_match_host(const cv::Mat& image, const ExtractorConfig& config, const std::vector<cv::Mat>& pyramid,
                              const PipelineSnapshot& snapshot);

}  // namespace orbgpu::test
