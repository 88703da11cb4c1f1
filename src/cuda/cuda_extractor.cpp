#include "orbgpu/cuda_extractor.hpp"

#include <cuda_runtime.h>

#include <cstdlib>
#include <cstring>
#include <string>
#include <stdexcept>

#include "../common/input_checks.hpp"
#include "../portable/portable_stages.hpp"
#include "cuda_resources.hpp"
#include "device_frame.hpp"
#include "frame_plan.hpp"
#include "orbgpu/arith/stereo.hpp"
#include "stage_profile.hpp"

namespace orbgpu {

using cuda::DeviceBuffer;

class CudaExtractor::Impl {
 public:
  Impl(const ExtractorConfig& config, int device)
      : config_(config), scales_(ScaleTables::compute(config)), device_(device) {
    int count = 0;
    const cudaError_t err = cudaGetDeviceCount(&count);
    if (err != cudaSuccess || count == 0)
      throw CudaError(std::string("orbgpu: no CUDA device available (") +
                      (err != cudaSuccess ? cudaGetErrorString(err) : "device count is 0") + ")");
    if (device < 0 || device >= count)
      throw CudaError("orbgpu: CUDA device " + std::to_string(device) + " does not exist (" +
                      std::to_string(count) + " present)");
    ORBGPU_CUDA_CHECK(cudaSetDevice(device_));
    stream_ = std::make_unique<cuda::Stream>();
    side_stream_ = std::make_unique<cuda::Stream>();
    blur_ready_ = std::make_unique<cuda::Event>();
    blur_done_ = std::make_unique<cuda::Event>();
    cuda::upload_brief_pattern();
  }

  ~Impl() {
    if (stream_) cudaStreamSynchronize(stream_->get());
  }

  // `calibration` (stereo only, may be null) asks for stereo matching of the pair.
  void submit_host(const std::vector<cv::Mat>& images, const std::vector<LappingArea>& laps,
                   bool stereo, const StereoCalibration* calibration = nullptr) {
    begin_submission();
    std::vector<cv::Size> sizes;
    for (const cv::Mat& m : images) sizes.push_back(m.size());
    ensure_plan(sizes);
    std::uint8_t* staging = staging_.get();
    write_params(staging, laps, calibration);
    matching_ = calibration != nullptr;
    for (int i = 0; i < plan_.images; ++i) {
      const cuda::DeviceLevel& d = plan_.level(i, 0);
      const cv::Mat& m = images[i];
      std::uint8_t* dst = staging + d.pixels;
      if (m.isContinuous()) {
        std::memcpy(dst, m.data, static_cast<size_t>(d.w) * d.h);
      } else {
        for (int y = 0; y < d.h; ++y) std::memcpy(dst + static_cast<size_t>(y) * d.w, m.ptr(y), d.w);
      }
      last_input_[i] = m;
    }
    ORBGPU_CUDA_CHECK(cudaMemcpyAsync(image_arena_.get(), staging, plan_.input_bytes,
                                      cudaMemcpyHostToDevice, stream()));
    graph_.launch(stream());
    pending_ = stereo ? Pending::Stereo : Pending::Mono;
  }

  void submit_device(const DeviceImage& image, LappingArea lap) {
    if (!image.data) throw std::invalid_argument("orbgpu: DeviceImage has a null data pointer");
    if (image.width < kMinImageSide || image.height < kMinImageSide || image.width > kMaxImageSide ||
        image.height > kMaxImageSide)
      throw std::invalid_argument("orbgpu: DeviceImage is " + std::to_string(image.width) + "x" +
                                  std::to_string(image.height) + "; sides must be in [" +
                                  std::to_string(kMinImageSide) + ", " + std::to_string(kMaxImageSide) + "]");
    if (image.pitch < static_cast<size_t>(image.width))
      throw std::invalid_argument("orbgpu: DeviceImage pitch is smaller than its width");
    begin_submission();
    ensure_plan({cv::Size(image.width, image.height)});
    write_params(staging_.get(), {lap}, nullptr);
    matching_ = false;
    const cuda::DeviceLevel& d = plan_.level(0, 0);
    ORBGPU_CUDA_CHECK(cudaMemcpyAsync(image_arena_.get(), staging_.get(), cuda::kParamsBytes,
                                      cudaMemcpyHostToDevice, stream()));
    ORBGPU_CUDA_CHECK(cudaMemcpy2DAsync(image_arena_.get() + d.pixels, d.w, image.data, image.pitch,
                                        d.w, d.h, cudaMemcpyDeviceToDevice, stream()));
    last_input_[0] = cv::Mat();
    graph_.launch(stream());
    pending_ = Pending::Mono;
  }

  std::vector<Features> collect(bool stereo) {
    if (pending_ == Pending::None) throw std::logic_error("orbgpu: collect() without a submission");
    if ((pending_ == Pending::Stereo) != stereo)
      throw std::logic_error(stereo ? "orbgpu: collect_stereo() after a mono submit()"
                                    : "orbgpu: collect() after submit_stereo()");
    pending_ = Pending::None;
    ORBGPU_CUDA_CHECK(cudaStreamSynchronize(stream()));
    std::vector<Features> out;
    for (int i = 0; i < plan_.images; ++i) out.push_back(parse(i));
    return out;
  }

  // The stereo matches of the last collected pair (empty unless it was submitted with a
  // calibration, and when the left image has no keypoints).
  StereoMatches matches() const {
    StereoMatches m;
    if (!matching_) return m;
    const std::uint8_t* base = output_host_.get();
    const int n = reinterpret_cast<const cuda::OutHeader*>(base + plan_.out_header[0])->count;
    const auto* values = reinterpret_cast<const float*>(base + plan_.out_stereo);
    m.u_right.assign(values, values + n);
    m.depth.assign(values + plan_.stereo_capacity, values + plan_.stereo_capacity + n);
    return m;
  }

  bool pending() const { return pending_ != Pending::None; }

  std::vector<cv::Mat> pyramid(int image) const {
    if (!have_plan_) return {};
    if (image < 0 || image >= plan_.images) throw std::out_of_range("orbgpu: no such image in the last frame");
    ORBGPU_CUDA_CHECK(cudaSetDevice(device_));
    constexpr int pad = arith::kEdgeThreshold;
    std::vector<cv::Mat> padded(plan_.nlevels), levels(plan_.nlevels);
    for (int l = 0; l < plan_.nlevels; ++l) {
      const cuda::DeviceLevel& d = plan_.level(image, l);
      padded[l].create(d.h + 2 * pad, d.w + 2 * pad, CV_8UC1);
      levels[l] = padded[l](cv::Rect(pad, pad, d.w, d.h));
      if (d.w == 0 || d.h == 0) continue;
      ORBGPU_CUDA_CHECK(cudaMemcpy2DAsync(levels[l].data, levels[l].step, image_arena_.get() + d.pixels,
                                          d.w, d.w, d.h, cudaMemcpyDeviceToHost, stream()));
    }
    ORBGPU_CUDA_CHECK(cudaStreamSynchronize(stream()));
    for (int l = 0; l < plan_.nlevels; ++l) {
      // Level 0 of a host ROI input takes the parent image's neighbours, as ORB-SLAM3 does.
      const cv::Mat& input = last_input_[image];
      const bool use_input = l == 0 && !input.empty() && input.size() == levels[0].size();
      portable::make_border(use_input ? input : levels[l], padded[l], pad, l != 0 || !use_input);
    }
    return levels;
  }

  cudaStream_t stream() const { return stream_->get(); }
  const ScaleTables& scales() const { return scales_; }
  const ExtractorConfig& config() const { return config_; }

  PipelineSnapshot snapshot() const {
    PipelineSnapshot snap;
    if (!have_plan_) return snap;
    ORBGPU_CUDA_CHECK(cudaSetDevice(device_));
    ORBGPU_CUDA_CHECK(cudaStreamSynchronize(stream()));
    std::vector<int> counts(plan_.levels.size()), cell_counts(plan_.cells.size());
    download(counts.data(), level_counts_.get(), counts.size());
    download(cell_counts.data(), cell_counts_.get(), cell_counts.size());
    for (int l = 0; l < plan_.nlevels; ++l) {
      const cuda::DeviceLevel& d = plan_.level(0, l);
      cv::Mat scores(d.h, d.w, CV_16S);
      download(scores.ptr<std::int16_t>(), scores_.get() + d.scores, static_cast<size_t>(d.w) * d.h);
      snap.scores.push_back(scores);
      int n = 0;
      for (int c = 0; c < d.n_cells; ++c) n += cell_counts[d.first_cell + c];
      std::vector<arith::Candidate> cands(n), kps(counts[l]);
      download(cands.data(), candidates_.get() + d.candidates, cands.size());
      download(kps.data(), keypoints_.get() + d.keypoints, kps.size());
      snap.candidates.push_back(std::move(cands));
      snap.keypoints.push_back(std::move(kps));
    }
    return snap;
  }

 private:
  enum class Pending { None, Mono, Stereo };

  template <class T>
  static void download(T* dst, const T* src, size_t n) {
    if (n > 0) ORBGPU_CUDA_CHECK(cudaMemcpy(dst, src, n * sizeof(T), cudaMemcpyDeviceToHost));
  }

  void begin_submission() {
    if (pending_ != Pending::None)
      throw std::logic_error("orbgpu: a frame is already submitted; collect() it first");
    ORBGPU_CUDA_CHECK(cudaSetDevice(device_));
  }

  void write_params(std::uint8_t* staging, const std::vector<LappingArea>& laps,
                    const StereoCalibration* calibration) const {
    cuda::FrameParams p{};
    for (size_t i = 0; i < laps.size(); ++i) {
      p.lap_begin[i] = laps[i].begin;
      p.lap_end[i] = laps[i].end;
    }
    if (calibration) {
      p.stereo_match = 1;
      p.stereo_bf = calibration->bf;
      p.stereo_max_d = arith::stereo_max_disparity(calibration->fx, calibration->bf);
    }
    std::memcpy(staging, &p, sizeof p);
  }

  void ensure_plan(const std::vector<cv::Size>& sizes) {
    if (have_plan_ && plan_.sizes == sizes) return;
    // Any failure below leaves no half-built plan behind.
    have_plan_ = false;
    plan_ = cuda::make_frame_plan(scales_, sizes);
    allocate();
    upload_tables();
    capture_graph();
    have_plan_ = true;
  }

  template <class T>
  static void grow(DeviceBuffer<T>& b, long long n) {
    b.resize(static_cast<size_t>(n > 0 ? n : 1));
  }

  void allocate() {
    ORBGPU_CUDA_CHECK(cudaStreamSynchronize(stream()));
    grow(levels_, static_cast<long long>(plan_.levels.size()));
    grow(cells_, static_cast<long long>(plan_.cells.size()));
    grow(xtaps_, static_cast<long long>(plan_.xtaps.size()));
    grow(ytaps_, static_cast<long long>(plan_.ytaps.size()));
    grow(image_arena_, plan_.image_bytes);
    grow(blurred_, plan_.blurred_bytes);
    grow(scores_, plan_.score_count);
    grow(slots_, plan_.candidate_count);
    grow(cell_counts_, static_cast<long long>(plan_.cells.size()));
    grow(candidates_, plan_.candidate_count);
    grow(nodes_, plan_.node_count);
    grow(free_nodes_, plan_.node_count);
    grow(keys_, plan_.candidate_count);
    grow(scratch_, plan_.candidate_count);
    grow(selected_, plan_.candidate_count);
    grow(expand_, plan_.expansion_count);
    grow(pending_list_, plan_.expansion_count);
    grow(keypoints_, plan_.keypoint_count);
    grow(pass_nodes_, plan_.pass_node_count);
    grow(pass_ints_, plan_.pass_int_count);
    grow(pass_best_, plan_.pass_best_count);
    grow(level_counts_, static_cast<long long>(plan_.levels.size()));
    grow(output_slots_, plan_.keypoint_count);
    grow(output_, plan_.output_bytes);
    grow(stereo_sads_, plan_.stereo_capacity);
    grow(stereo_scales_, static_cast<long long>(plan_.stereo_scales.size()));
    // The download copies whole output slots, also those no kernel writes in a frame; defined
    // bytes there keep compute-sanitizer's initcheck clean at no per-frame cost.
    ORBGPU_CUDA_CHECK(cudaMemset(output_.get(), 0, output_.size()));
    staging_.resize(static_cast<size_t>(plan_.input_bytes));
    output_host_.resize(static_cast<size_t>(plan_.output_bytes));
  }

  template <class T>
  void upload(DeviceBuffer<T>& dst, const std::vector<T>& src) {
    if (src.empty()) return;
    ORBGPU_CUDA_CHECK(cudaMemcpy(dst.get(), src.data(), src.size() * sizeof(T), cudaMemcpyHostToDevice));
  }

  void upload_tables() {
    upload(levels_, plan_.levels);
    upload(cells_, plan_.cells);
    upload(xtaps_, plan_.xtaps);
    upload(ytaps_, plan_.ytaps);
    upload(stereo_scales_, plan_.stereo_scales);
  }

  cuda::DeviceFrame device_frame() const {
    cuda::DeviceFrame f{};
    f.images = plan_.images;
    f.nlevels = plan_.nlevels;
    f.n_levels = static_cast<int>(plan_.levels.size());
    f.n_cells = static_cast<int>(plan_.cells.size());
    f.levels = levels_.get();
    f.cells = cells_.get();
    f.xtaps = xtaps_.get();
    f.ytaps = ytaps_.get();
    f.params = reinterpret_cast<const cuda::FrameParams*>(image_arena_.get());
    f.image_arena = image_arena_.get();
    f.blurred = blurred_.get();
    f.scores = scores_.get();
    f.slots = slots_.get();
    f.cell_counts = cell_counts_.get();
    f.candidates = candidates_.get();
    f.nodes = nodes_.get();
    f.free_nodes = free_nodes_.get();
    f.keys = keys_.get();
    f.scratch = scratch_.get();
    f.selected = selected_.get();
    f.expand = expand_.get();
    f.pending = pending_list_.get();
    f.pass_nodes = pass_nodes_.get();
    f.pass_ints = pass_ints_.get();
    f.pass_best = pass_best_.get();
    f.keypoints = keypoints_.get();
    f.level_counts = level_counts_.get();
    f.output_slots = output_slots_.get();
    f.output = output_.get();
    f.out_stereo = plan_.out_stereo;
    f.stereo_capacity = plan_.stereo_capacity;
    f.stereo_sads = stereo_sads_.get();
    f.stereo_scales = stereo_scales_.get();
    for (int i = 0; i < plan_.images; ++i) {
      f.out_header[i] = plan_.out_header[i];
      f.out_keypoints[i] = plan_.out_keypoints[i];
      f.out_descriptors[i] = plan_.out_descriptors[i];
    }
    f.ini_threshold = config_.ini_th_fast;
    f.min_threshold = config_.min_th_fast;
    f.rounding = config_.rounding == DescriptorRounding::Fused ? arith::OffsetRounding::Fused
                                                               : arith::OffsetRounding::Separate;
    return f;
  }

  // `mark` is called after each stage with its name (stage profiling records an event there).
  // With `fork` the blur runs on a side stream beside FAST and the quadtree (it needs only the
  // pyramid); stage profiling runs every stage in line to time each one.
  template <class Mark>
  void enqueue_pipeline(cudaStream_t s, Mark mark, bool fork) const {
    const cuda::DeviceFrame f = device_frame();
    for (int l = 1; l < plan_.nlevels; ++l) cuda::launch_resize_level(f, plan_, l, s);
    mark("pyramid");
    if (fork) {
      ORBGPU_CUDA_CHECK(cudaEventRecord(blur_ready_->get(), s));
      ORBGPU_CUDA_CHECK(cudaStreamWaitEvent(side_stream_->get(), blur_ready_->get(), 0));
      cuda::launch_blur(f, plan_, side_stream_->get());
      ORBGPU_CUDA_CHECK(cudaEventRecord(blur_done_->get(), side_stream_->get()));
    }
    cuda::launch_fast_scores(f, plan_, s);
    cuda::launch_fast_cells(f, plan_, s);
    mark("fast");
    cuda::launch_octree(f, plan_, parallel_octree_, s);
    mark("octree");
    if (fork) {
      ORBGPU_CUDA_CHECK(cudaStreamWaitEvent(s, blur_done_->get(), 0));
    } else {
      cuda::launch_blur(f, plan_, s);
    }
    mark("blur");
    cuda::launch_output_slots(f, plan_, s);
    mark("assembly");
    cuda::launch_describe(f, plan_, s);
    mark("orientation+descriptors");
    cuda::launch_stereo_matching(f, plan_, s);
    mark("stereo matching");
    ORBGPU_CUDA_CHECK(cudaMemcpyAsync(output_host_.get(), output_.get(), plan_.output_bytes,
                                      cudaMemcpyDeviceToHost, s));
    mark("download");
  }

 public:
  std::vector<std::pair<std::string, float>> profile(const std::vector<cv::Mat>& images,
                                                     const std::vector<LappingArea>& laps,
                                                     const StereoCalibration* calibration) {
    submit_host(images, laps, images.size() == 2, calibration);
    collect(images.size() == 2);  // plans, allocates and warms up
    begin_submission();
    std::vector<std::pair<std::string, cudaEvent_t>> events;
    auto record = [&](const char* name) {
      cudaEvent_t e;
      ORBGPU_CUDA_CHECK(cudaEventCreate(&e));
      ORBGPU_CUDA_CHECK(cudaEventRecord(e, stream()));
      events.emplace_back(name, e);
    };
    record("start");
    ORBGPU_CUDA_CHECK(cudaMemcpyAsync(image_arena_.get(), staging_.get(), plan_.input_bytes,
                                      cudaMemcpyHostToDevice, stream()));
    record("upload");
    enqueue_pipeline(stream(), record, false);
    ORBGPU_CUDA_CHECK(cudaStreamSynchronize(stream()));
    std::vector<std::pair<std::string, float>> out;
    for (size_t i = 1; i < events.size(); ++i) {
      float ms = 0;
      ORBGPU_CUDA_CHECK(cudaEventElapsedTime(&ms, events[i - 1].second, events[i].second));
      out.emplace_back(events[i].first, ms);
    }
    for (auto& e : events) cudaEventDestroy(e.second);
    return out;
  }

 private:

  void capture_graph() {
    graph_.reset();
    ORBGPU_CUDA_CHECK(cudaStreamBeginCapture(stream(), cudaStreamCaptureModeThreadLocal));
    try {
      enqueue_pipeline(stream(), [](const char*) {}, true);
    } catch (...) {
      cudaGraph_t g = nullptr;
      cudaStreamEndCapture(stream(), &g);
      if (g) cudaGraphDestroy(g);
      throw;
    }
    cudaGraph_t graph = nullptr;
    ORBGPU_CUDA_CHECK(cudaStreamEndCapture(stream(), &graph));
    graph_.assign(graph);
  }

  Features parse(int image) const {
    const std::uint8_t* base = output_host_.get();
    const auto* h = reinterpret_cast<const cuda::OutHeader*>(base + plan_.out_header[image]);
    if (h->pad[0] == cuda::kStereoBadInput)
      throw std::invalid_argument("orbgpu: stereo matching: a SAD window leaves its pyramid level");
    if (h->pad[0] != cuda::kNoError)
      throw std::runtime_error("orbgpu: internal error: a device buffer capacity was exceeded (code " +
                               std::to_string(h->pad[0]) + ")");
    Features f;
    const int n = h->count;
    f.mono_count = h->mono;
    if (n == 0) return f;
    const auto* kps = reinterpret_cast<const cuda::OutKeypoint*>(base + plan_.out_keypoints[image]);
    f.keypoints.reserve(n);
    for (int i = 0; i < n; ++i)
      f.keypoints.emplace_back(kps[i].x, kps[i].y, kps[i].size, kps[i].angle, kps[i].response,
                               kps[i].octave, -1);
    f.descriptors.create(n, 32, CV_8U);
    std::memcpy(f.descriptors.data, base + plan_.out_descriptors[image], static_cast<size_t>(n) * 32);
    return f;
  }

  ExtractorConfig config_;
  ScaleTables scales_;
  int device_;
  std::unique_ptr<cuda::Stream> stream_;
  std::unique_ptr<cuda::Stream> side_stream_;  // joins stream_'s graph capture for the blur
  std::unique_ptr<cuda::Event> blur_ready_, blur_done_;
  cuda::FramePlan plan_;
  bool have_plan_ = false;
  Pending pending_ = Pending::None;
  bool matching_ = false;
  cv::Mat last_input_[cuda::kMaxImages];

  DeviceBuffer<cuda::DeviceLevel> levels_;
  DeviceBuffer<cuda::DeviceCell> cells_;
  DeviceBuffer<arith::ResizeXTap> xtaps_;
  DeviceBuffer<arith::ResizeYTap> ytaps_;
  DeviceBuffer<std::uint8_t> image_arena_, blurred_;
  DeviceBuffer<std::int16_t> scores_;
  DeviceBuffer<arith::Candidate> slots_, candidates_, keypoints_;
  DeviceBuffer<int> cell_counts_, free_nodes_, keys_, scratch_, selected_;
  DeviceBuffer<int> level_counts_, output_slots_;
  DeviceBuffer<arith::OctreeNode> nodes_;
  DeviceBuffer<arith::OctreeExpansion> expand_, pending_list_;
  DeviceBuffer<arith::PassNode> pass_nodes_;
  DeviceBuffer<int> pass_ints_;
  DeviceBuffer<unsigned long long> pass_best_;
  // ORBGPU_OCTREE=sequential selects the one-thread quadtree kernel (for diagnosis).
  bool parallel_octree_ = !(std::getenv("ORBGPU_OCTREE") && std::string(std::getenv("ORBGPU_OCTREE")) == "sequential");
  DeviceBuffer<std::uint8_t> output_;
  DeviceBuffer<int> stereo_sads_;
  DeviceBuffer<float> stereo_scales_;
  cuda::PinnedBuffer<std::uint8_t> staging_, output_host_;
  cuda::GraphExec graph_;
};

CudaExtractor::CudaExtractor(const ExtractorConfig& config, int device)
    : impl_(std::make_unique<Impl>(config, device)) {}
CudaExtractor::~CudaExtractor() = default;
CudaExtractor::CudaExtractor(CudaExtractor&&) noexcept = default;
CudaExtractor& CudaExtractor::operator=(CudaExtractor&&) noexcept = default;

Features CudaExtractor::extract(const cv::Mat& gray, LappingArea lapping) {
  submit(gray, lapping);
  return collect();
}
Features CudaExtractor::extract(const DeviceImage& image, LappingArea lapping) {
  submit(image, lapping);
  return collect();
}
StereoFeatures CudaExtractor::extract_stereo(const cv::Mat& left, const cv::Mat& right,
                                             LappingArea left_lapping, LappingArea right_lapping) {
  submit_stereo(left, right, left_lapping, right_lapping);
  return collect_stereo();
}
StereoFeatures CudaExtractor::extract_stereo(const cv::Mat& left, const cv::Mat& right,
                                             const StereoCalibration& calibration) {
  submit_stereo(left, right, calibration);
  return collect_stereo();
}
void CudaExtractor::submit(const cv::Mat& gray, LappingArea lapping) {
  check_input_image(gray, "input image");
  impl_->submit_host({gray}, {lapping}, false);
}
void CudaExtractor::submit(const DeviceImage& image, LappingArea lapping) {
  impl_->submit_device(image, lapping);
}
void CudaExtractor::submit_stereo(const cv::Mat& left, const cv::Mat& right,
                                  LappingArea left_lapping, LappingArea right_lapping) {
  check_input_image(left, "left image");
  check_input_image(right, "right image");
  impl_->submit_host({left, right}, {left_lapping, right_lapping}, true);
}
void CudaExtractor::submit_stereo(const cv::Mat& left, const cv::Mat& right,
                                  const StereoCalibration& calibration) {
  check_stereo_input(left, right, calibration);
  impl_->submit_host({left, right}, {LappingArea{0, 0}, LappingArea{0, 0}}, true, &calibration);
}
bool CudaExtractor::pending() const { return impl_->pending(); }
Features CudaExtractor::collect() { return std::move(impl_->collect(false)[0]); }
StereoFeatures CudaExtractor::collect_stereo() {
  std::vector<Features> f = impl_->collect(true);
  return StereoFeatures{std::move(f[0]), std::move(f[1]), impl_->matches()};
}
std::vector<cv::Mat> CudaExtractor::pyramid(int image) const { return impl_->pyramid(image); }
PipelineSnapshot snapshot_pipeline(const CudaExtractor& ex) { return ex.impl_->snapshot(); }
std::vector<std::pair<std::string, float>> profile_stages(CudaExtractor& ex, const std::vector<cv::Mat>& images,
                                                          const std::vector<LappingArea>& laps,
                                                          const StereoCalibration* calibration) {
  return ex.impl_->profile(images, laps, calibration);
}
void* CudaExtractor::stream() const { return impl_->stream(); }
const ScaleTables& CudaExtractor::scales() const { return impl_->scales(); }
const ExtractorConfig& CudaExtractor::config() const { return impl_->config(); }

}  // namespace orbgpu
