#pragma once
// What crosses between the host and a frame's arena, for the GPU and the host executor alike:
// the per-frame upload (FrameParams and the level-0 pixels), the results in the output region,
// and the intermediate buffers read back for tests.
#include <cstdint>
#include <functional>
#include <vector>

#include <opencv2/core.hpp>

#include "frame_arena.hpp"
#include "orbgpu/features.hpp"
#include "orbgpu/stereo.hpp"
#include "pipeline_snapshot.hpp"

namespace orbgpu::cuda {

// `calibration` (a stereo pair only, may be null) asks for stereo matching.
FrameParams frame_params(const std::vector<LappingArea>& laps, const StereoCalibration* calibration);

// Writes the upload, plan.input_bytes: the params, then each image's pixels at its level-0 offset.
void write_frame_input(const FramePlan& plan, const FrameParams& params, const std::vector<cv::Mat>& images,
                       std::uint8_t* upload);

// Image `image`'s keypoints and descriptors from a copy of the output region. Throws
// std::invalid_argument for a stereo window that leaves its level, std::runtime_error when a
// kernel reported an exceeded capacity (an orbgpu bug).
Features read_features(const FramePlan& plan, const std::uint8_t* output, int image);
StereoMatches read_matches(const FramePlan& plan, const std::uint8_t* output);

// Copies `bytes` bytes at arena offset `offset` to `destination`.
using ArenaReader = std::function<void(void* destination, long long offset, long long bytes)>;

// The pyramid of image `image`, padded as ORB-SLAM3's mvImagePyramid, from a host copy of the
// image arena (plan.image_bytes). `inputs` are the frame's host images (empty Mats for device
// input): level 0 takes its border from the input when that is the same size (ORB-SLAM3 pads an
// ROI with the parent's neighbours). Throws std::out_of_range for an image the frame lacks.
std::vector<cv::Mat> read_pyramid(const FramePlan& plan, int image, const std::vector<cv::Mat>& inputs,
                                  const std::uint8_t* image_arena);
// `frame` is bound to the arena at `base`; the reader copies from arena offsets.
PipelineSnapshot read_snapshot(const FramePlan& plan, const DeviceFrame& frame, const std::uint8_t* base,
                               const ArenaReader& read);

}  // namespace orbgpu::cuda
