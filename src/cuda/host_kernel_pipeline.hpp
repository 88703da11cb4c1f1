#pragma once
// The Cuda backend's kernels (kernels/*.hpp) run on the CPU by the host executor, over the same
// frame plan, arena layout, upload and output parsing as CudaExtractor: how CI tests the
// kernels' own logic without a GPU. Slow (one thread at a time); for tests and diagnosis.
//
// Each frame poisons the arena's work buffers and each block's shared memory first, so a kernel
// that reads what no kernel of the frame wrote gives wrong output here rather than passing on
// zeros. ThreadOrder::Reverse runs threads, warps and blocks backwards and the blur before FAST
// (on the GPU the blur runs beside FAST and the quadtree): results must not change.
#include <cstdint>
#include <functional>
#include <vector>

#include <opencv2/core.hpp>

#include "exec/host_executor.hpp"
#include "frame_arena.hpp"
#include "frame_io.hpp"
#include "orbgpu/extractor_config.hpp"
#include "orbgpu/features.hpp"
#include "orbgpu/scale_tables.hpp"
#include "orbgpu/stereo.hpp"
#include "pipeline_snapshot.hpp"

namespace orbgpu::cuda {

class HostKernelPipeline {
 public:
  explicit HostKernelPipeline(const ExtractorConfig& config, exec::ThreadOrder order = exec::ThreadOrder::Forward,
                              bool parallel_octree = true);

  Features extract(const cv::Mat& gray, LappingArea lapping = {});
  StereoFeatures extract_stereo(const cv::Mat& left, const cv::Mat& right, LappingArea left_lapping = {},
                                LappingArea right_lapping = {});
  StereoFeatures extract_stereo(const cv::Mat& left, const cv::Mat& right, const StereoCalibration& calibration);

  // Tests only: changes each new frame plan before use (e.g. shrinks a capacity, to check that
  // the kernels detect and report reaching it). Takes effect from the next new plan.
  void adjust_plans(std::function<void(FramePlan&)> adjust) {
    adjust_ = std::move(adjust);
    have_plan_ = false;
  }

  // The last frame's padded pyramid of `image` and intermediate buffers (as CudaExtractor's).
  std::vector<cv::Mat> pyramid(int image = 0) const;
  PipelineSnapshot snapshot() const;

 private:
  std::vector<Features> run(const std::vector<cv::Mat>& images, const std::vector<LappingArea>& laps,
                            const StereoCalibration* calibration);
  void ensure_plan(const std::vector<cv::Size>& sizes);
  void run_stages();
  ArenaReader reader() const;

  ExtractorConfig config_;
  ScaleTables scales_;
  exec::ThreadOrder order_;
  bool parallel_octree_;
  FramePlan plan_;
  bool have_plan_ = false;
  FrameArena layout_{};
  std::vector<std::uint8_t> arena_;
  DeviceFrame frame_{};
  std::vector<cv::Mat> last_input_;
  std::function<void(FramePlan&)> adjust_;
};

}  // namespace orbgpu::cuda
