// Per-stage device times of the Cuda pipeline (CUDA events; reported as manual time).
#include <benchmark/benchmark.h>

#include "bench_images.hpp"
#include "orbgpu/extractor.hpp"
#ifdef ORBGPU_WITH_CUDA
#include "cuda/stage_profile.hpp"
#endif

namespace orbgpu::bench {
namespace {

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
  const std::pair<const char*, cv::Size> sizes[] = {{"752x480", {752, 480}}, {"1241x376", {1241, 376}}, {"512x512", {512, 512}}};
  for (const auto& [name, size] : sizes)
    for (const char* stage : {"upload", "pyramid", "fast", "octree", "blur", "assembly", "orientation+descriptors", "download"})
      benchmark::RegisterBenchmark((std::string("CudaStage/") + stage + "/" + name).c_str(), gpu_stage, size,
                                   size.width == 1241 ? 2000 : 1200, std::string(stage))
          ->UseManualTime()->Unit(benchmark::kMicrosecond)->Iterations(50);
  return true;
}();
#endif

}  // namespace
}  // namespace orbgpu::bench
