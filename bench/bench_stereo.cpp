// The stereo front end: matching alone on the host matchers, the whole pair with matching on the
// Reference backend (one thread) and on the Cuda backend, and the Cuda stages of a matched pair.
// Pairs are rectified by construction: the right image is the left shifted by a row-dependent
// disparity, plus noise, so the matcher does real work.
#include <benchmark/benchmark.h>
#include <opencv2/core/utility.hpp>

#include <map>

#include "bench_images.hpp"
#include "orbgpu/extractor.hpp"
#ifdef ORBGPU_WITH_CUDA
#include "cuda/stage_profile.hpp"
#include "orbgpu/cuda_extractor.hpp"
#endif

namespace orbgpu::bench {
namespace {

struct StereoSize {
  const char* name;
  cv::Size size;
  int nfeatures;
  StereoCalibration calibration;
};
const StereoSize kStereoSizes[] = {{"752x480_EuRoC", {752, 480}, 1200, {435.2f, 47.872f}},
                                   {"1241x376_KITTI", {1241, 376}, 2000, {718.856f, 386.1448f}}};

struct Pair {
  cv::Mat left, right;
};

const std::vector<Pair>& pairs(cv::Size size) {
  static std::map<std::pair<int, int>, std::vector<Pair>> cache;
  std::vector<Pair>& out = cache[{size.width, size.height}];
  if (!out.empty()) return out;
  cv::RNG rng(17);
  for (const cv::Mat& left : frames(size)) {
    cv::Mat right(left.size(), CV_8UC1);
    for (int y = 0; y < left.rows; ++y) {
      const int shift = 3 + (y * 5) / left.rows * 4;
      for (int x = 0; x < left.cols; ++x)
        right.at<std::uint8_t>(y, x) = left.at<std::uint8_t>(y, std::min(left.cols - 1, x + shift));
    }
    cv::Mat noise(left.size(), CV_8SC1), noisy;
    rng.fill(noise, cv::RNG::UNIFORM, -2, 3);
    cv::add(right, noise, noisy, cv::noArray(), CV_8U);
    out.push_back({left, noisy});
  }
  return out;
}

ExtractorConfig config_for(const StereoSize& s) {
  ExtractorConfig c;
  c.nfeatures = s.nfeatures;
  return c;
}

void host_matcher(benchmark::State& state, StereoSize s, StereoMatcher matcher) {
  cv::setNumThreads(1);
  Extractor ex(config_for(s), Backend::Reference);
  struct Prepared {
    StereoFeatures features;
    std::vector<cv::Mat> left_levels, right_levels;
  };
  std::vector<Prepared> prepared;
  for (const Pair& p : pairs(s.size)) {
    Prepared q;
    q.features = ex.extract_stereo(p.left, p.right, LappingArea{0, 0}, LappingArea{0, 0});
    for (const cv::Mat& m : ex.stereo_pyramid(0)) q.left_levels.push_back(m.clone());
    for (const cv::Mat& m : ex.stereo_pyramid(1)) q.right_levels.push_back(m.clone());
    prepared.push_back(std::move(q));
  }
  size_t i = 0, matched = 0;
  for (auto _ : state) {
    const Prepared& q = prepared[i++ % prepared.size()];
    const StereoMatches m = match_stereo(q.features.left, q.features.right, q.left_levels,
                                         q.right_levels, ex.scales(), s.calibration, matcher);
    for (float u : m.u_right) matched += u != -1.0f;
  }
  state.counters["matched"] = static_cast<double>(matched) / state.iterations();
}

void host_pair(benchmark::State& state, StereoSize s) {
  cv::setNumThreads(1);
  Extractor ex(config_for(s), Backend::Reference);
  size_t i = 0;
  for (auto _ : state) {
    const Pair& p = pairs(s.size)[i++ % pairs(s.size).size()];
    benchmark::DoNotOptimize(ex.extract_stereo(p.left, p.right, s.calibration));
  }
}

#ifdef ORBGPU_WITH_CUDA
void gpu_pair(benchmark::State& state, StereoSize s) {
  if (!cuda_available()) {
    state.SkipWithError("no CUDA device");
    return;
  }
  CudaExtractor ex(config_for(s));
  const auto& ps = pairs(s.size);
  ex.extract_stereo(ps[0].left, ps[0].right, s.calibration);
  size_t i = 0, matched = 0;
  for (auto _ : state) {
    const Pair& p = ps[i++ % ps.size()];
    const StereoFeatures f = ex.extract_stereo(p.left, p.right, s.calibration);
    for (float u : f.matches.u_right) matched += u != -1.0f;
  }
  state.counters["matched"] = static_cast<double>(matched) / state.iterations();
  state.counters["pairs_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void gpu_stereo_stage(benchmark::State& state, StereoSize s, std::string stage) {
  if (!cuda_available()) {
    state.SkipWithError("no CUDA device");
    return;
  }
  CudaExtractor ex(config_for(s));
  const auto& ps = pairs(s.size);
  size_t i = 0;
  for (auto _ : state) {
    const Pair& p = ps[i++ % ps.size()];
    const auto stages = profile_stages(ex, {p.left, p.right}, {LappingArea{0, 0}, LappingArea{0, 0}}, &s.calibration);
    double ms = -1;
    for (const auto& st : stages)
      if (st.first == stage) ms = st.second;
    state.SetIterationTime(ms / 1e3);
  }
}
#endif

const bool kRegistered = [] {
  for (const StereoSize& s : kStereoSizes) {
    benchmark::RegisterBenchmark((std::string("StereoMatch/Reference_1thread/") + s.name).c_str(), host_matcher, s,
                                 StereoMatcher::Reference)->Unit(benchmark::kMicrosecond)->MinTime(0.3);
    benchmark::RegisterBenchmark((std::string("StereoMatch/Portable_1thread/") + s.name).c_str(), host_matcher, s,
                                 StereoMatcher::Portable)->Unit(benchmark::kMicrosecond)->MinTime(0.3);
    benchmark::RegisterBenchmark((std::string("EndToEnd/Reference_stereo_matched_1thread/") + s.name).c_str(), host_pair, s)
        ->Unit(benchmark::kMillisecond)->MinTime(0.3);
#ifdef ORBGPU_WITH_CUDA
    benchmark::RegisterBenchmark((std::string("EndToEnd/Cuda_stereo_matched/") + s.name).c_str(), gpu_pair, s)
        ->Unit(benchmark::kMicrosecond)->MinTime(0.5)->UseRealTime();
    for (const char* stage : {"upload", "pyramid", "fast", "octree", "blur", "assembly", "orientation+descriptors",
                              "stereo matching", "download"})
      benchmark::RegisterBenchmark((std::string("CudaStereoStage/") + stage + "/" + s.name).c_str(), gpu_stereo_stage, s,
                                   std::string(stage))
          ->UseManualTime()->Unit(benchmark::kMicrosecond)->Iterations(50);
#endif
  }
  return true;
}();

}  // namespace
}  // namespace orbgpu::bench
