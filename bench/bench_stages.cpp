// Per-stage times: device times of the Cuda pipeline (CUDA events) and wall-clock times of the
// Reference and Portable host pipelines, all reported as manual time.
#include <benchmark/benchmark.h>

#include "bench_images.hpp"
#include "common/host_stage_times.hpp"
#include "orbgpu/extractor.hpp"
#ifdef ORBGPU_WITH_CUDA
#include "cuda/stage_profile.hpp"
#endif

namespace orbgpu::bench {
namespace {

struct StageSize {
  const char* name;
  cv::Size size;
  int nfeatures;
};
const StageSize kStageSizes[] = {{"752x480", {752, 480}, 1200}, {"1241x376", {1241, 376}, 2000}, {"512x512", {512, 512}, 1000}};

// One frame through a host pipeline per iteration; the time of one of its stages.
void cpu_stage(benchmark::State& state, StageSize size, Backend backend, std::string stage) {
  ExtractorConfig c;
  c.nfeatures = size.nfeatures;
  const auto& f = frames(size.size);
  size_t i = 0;
  for (auto _ : state) {
    double ms = 0;
    for (const auto& [name, t] : profile_host_stages(backend, c, f[i++ % f.size()], LappingArea{0, 0}))
      if (name == stage) ms = t;
    state.SetIterationTime(ms / 1e3);
  }
}

const bool kHostRegistered = [] {
  for (const StageSize& size : kStageSizes)
    for (const Backend backend : {Backend::Reference, Backend::Portable})
      for (const char* stage : {"pyramid", "fast", "octree", "orientation", "blur", "descriptors", "assembly"})
        benchmark::RegisterBenchmark(
            (std::string(backend == Backend::Reference ? "ReferenceStage/" : "PortableStage/") + stage + "/" + size.name).c_str(),
            cpu_stage, size, backend, std::string(stage))
            ->UseManualTime()->Unit(benchmark::kMicrosecond)->Iterations(backend == Backend::Reference ? 20 : 5);
  return true;
}();

#ifdef ORBGPU_WITH_CUDA
void gpu_stage(benchmark::State& state, cv::Size size, int nfeatures, std::string stage) {
  if (!cuda_available()) {
    state.SkipWithError("no CUDA device");
    return;
  }
  ExtractorConfig c;
  c.nfeatures = nfeatures;
  CudaExtractor ex(c);
  const auto& f = frames(size);
  size_t i = 0;
  for (auto _ : state) {
    const auto stages = profile_stages(ex, {f[i++ % f.size()]}, {LappingArea{0, 0}});
    double ms = -1;
    for (const auto& s : stages)
      if (s.first == stage) ms = s.second;
    state.SetIterationTime(ms / 1e3);
  }
}

const bool kRegistered = [] {
  for (const StageSize& size : kStageSizes)
    for (const char* stage : {"upload", "pyramid", "fast", "octree", "blur", "assembly", "orientation+descriptors", "download"})
      benchmark::RegisterBenchmark((std::string("CudaStage/") + stage + "/" + size.name).c_str(), gpu_stage, size.size,
                                   size.nfeatures, std::string(stage))
          ->UseManualTime()->Unit(benchmark::kMicrosecond)->Iterations(50);
  return true;
}();
#endif

}  // namespace
}  // namespace orbgpu::bench
