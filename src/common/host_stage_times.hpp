#pragma once
// Wall-clock time of each stage of the host pipeline, for the benchmarks (not public API).
#include <chrono>
#include <string>
#include <utility>
#include <vector>

#include <opencv2/core.hpp>

#include "orbgpu/extractor.hpp"

namespace orbgpu {

// Seconds spent per stage, summed over the levels of the frames extracted while attached.
struct HostStageTimes {
  double pyramid = 0, fast = 0, octree = 0, orientation = 0, blur = 0, descriptors = 0, assembly = 0;
};

// Adds the time from its construction to its destruction to one field; with null times it
// does nothing, not even read the clock (it sits in every host extraction).
class ScopedStageTime {
 public:
  ScopedStageTime(HostStageTimes* times, double HostStageTimes::*field) : times_(times), field_(field) {
    if (times_) start_ = std::chrono::steady_clock::now();
  }
  ~ScopedStageTime() {
    if (times_) times_->*field_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }
  ScopedStageTime(const ScopedStageTime&) = delete;
  ScopedStageTime& operator=(const ScopedStageTime&) = delete;

 private:
  HostStageTimes* times_;
  double HostStageTimes::*field_;
  std::chrono::steady_clock::time_point start_;
};

// Extracts `image` once with a Reference or Portable pipeline and returns each stage's time in
// milliseconds, named as the Cuda profile names them where the stage is the same.
std::vector<std::pair<std::string, double>> profile_host_stages(Backend backend, const ExtractorConfig& config,
                                                                const cv::Mat& image, LappingArea lapping);

}  // namespace orbgpu
