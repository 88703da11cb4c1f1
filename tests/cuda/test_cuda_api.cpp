// On a GPU: stereo batching, asynchronous use, device input, pyramid access, concurrency.
#include <cuda_runtime.h>

#include <cstdlib>
#include <memory>
#include <thread>

#include "cuda_test_support.hpp"
#include "support/golden.hpp"
#include "orbgpu/cuda_extractor.hpp"
#include "orbgpu/stereo_dump.hpp"

namespace orbgpu::test {
namespace {

std::string reference_dump(const cv::Mat& img, LappingArea lap, const ExtractorConfig& c = {}) {
  Extractor ref(c, Backend::Reference);
  return dump_of(ref.extract(img, lap), img.size());
}

TEST(CudaApi, StereoPairEqualsTwoReferenceExtractions) {
  ORBGPU_REQUIRE_GPU();
  CudaExtractor gpu;
  for (int i = 0; i < 4; ++i) {
    const cv::Mat l = textured_image(752, 480, 10 + i), r = textured_image(752, 480, 20 + i);
    const StereoFeatures s = gpu.extract_stereo(l, r, LappingArea{0, 0}, LappingArea{0, 511});
    EXPECT_EQ(first_difference(reference_dump(l, {0, 0}), dump_of(s.left, l.size())), "");
    EXPECT_EQ(first_difference(reference_dump(r, {0, 511}), dump_of(s.right, r.size())), "");
  }
  // Different sizes in one pair are allowed.
  const cv::Mat l = textured_image(640, 480, 3), r = textured_image(500, 333, 4);
  const StereoFeatures s = gpu.extract_stereo(l, r);
  EXPECT_EQ(first_difference(reference_dump(l, {}), dump_of(s.left, l.size())), "");
  EXPECT_EQ(first_difference(reference_dump(r, {}), dump_of(s.right, r.size())), "");
}

// One device submission extracts and matches the pair: the Cuda backend reports the call's
// total only, never invented parts, and the timed call gives the untimed call's bytes.
TEST(CudaApi, TimedStereoCallReportsTheTotalOnly) {
  ORBGPU_REQUIRE_GPU();
  const StereoCalibration calibration{435.2f, 47.872f};
  Extractor untimed({}, Backend::Cuda), timed({}, Backend::Cuda);
  const auto [l, r] = shifted_pair(752, 480, 6);
  const StereoFeatures expected = untimed.extract_stereo(l, r, calibration);
  ExtractionTimes times;
  times.left_ms = 1.0;  // a stale value the call must clear
  const StereoFeatures got = timed.extract_stereo(l, r, calibration, times);
  EXPECT_EQ(first_difference(dump_of(expected.left, l.size()), dump_of(got.left, l.size())), "");
  EXPECT_EQ(first_difference(dump_of(expected.right, r.size()), dump_of(got.right, r.size())), "");
  EXPECT_EQ(format_stereo_dump(expected, l.size(), calibration), format_stereo_dump(got, l.size(), calibration));
  EXPECT_GT(times.total_ms, 0.0);
  EXPECT_FALSE(times.left_ms || times.right_ms || times.stereo_matching_ms);
}

TEST(CudaApi, RepeatedRunsAndSizeChangesAreIdentical) {
  ORBGPU_REQUIRE_GPU();
  CudaExtractor gpu;
  const cv::Mat a = textured_image(752, 480, 5), b = textured_image(1241, 376, 6);
  const std::string da = reference_dump(a, {0, 1000}), db = reference_dump(b, {0, 1000});
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(first_difference(da, dump_of(gpu.extract(a, {0, 1000}), a.size())), "") << i;
    EXPECT_EQ(first_difference(db, dump_of(gpu.extract(b, {0, 1000}), b.size())), "") << i;
  }
}

TEST(CudaApi, AsynchronousSubmitAndCollect) {
  ORBGPU_REQUIRE_GPU();
  CudaExtractor gpu;
  const cv::Mat a = textured_image(752, 480, 7);
  EXPECT_THROW(gpu.collect(), std::logic_error);
  gpu.submit(a, {0, 1000});
  EXPECT_TRUE(gpu.pending());
  EXPECT_THROW(gpu.submit(a), std::logic_error);
  EXPECT_THROW(gpu.collect_stereo(), std::logic_error);
  EXPECT_EQ(first_difference(reference_dump(a, {0, 1000}), dump_of(gpu.collect(), a.size())), "");
  EXPECT_FALSE(gpu.pending());
  EXPECT_NE(gpu.stream(), nullptr);
}

TEST(CudaApi, DeviceMemoryInput) {
  ORBGPU_REQUIRE_GPU();
  const cv::Mat a = textured_image(753, 481, 8);
  void* raw = nullptr;
  size_t pitch = 0;
  ASSERT_EQ(cudaMallocPitch(&raw, &pitch, a.cols, a.rows), cudaSuccess);
  const std::unique_ptr<void, cudaError_t (*)(void*)> owner(raw, cudaFree);
  auto* d = static_cast<std::uint8_t*>(raw);
  ASSERT_EQ(cudaMemcpy2D(d, pitch, a.data, a.step, a.cols, a.rows, cudaMemcpyHostToDevice), cudaSuccess);
  CudaExtractor gpu;
  const Features f = gpu.extract(DeviceImage{d, pitch, a.cols, a.rows}, {0, 0});
  EXPECT_EQ(first_difference(reference_dump(a, {0, 0}), dump_of(f, a.size())), "");
  EXPECT_THROW(gpu.extract(DeviceImage{nullptr, 100, 100, 100}), std::invalid_argument);
  EXPECT_THROW(gpu.extract(DeviceImage{d, 10, 100, 100}), std::invalid_argument);
}

TEST(CudaApi, PyramidEqualsTheReferencePyramidIncludingPadding) {
  ORBGPU_REQUIRE_GPU();
  const cv::Mat parent = textured_image(800, 600, 9);
  for (const cv::Mat& img : {parent, parent(cv::Rect(10, 7, 752, 480))}) {
    Extractor gpu({}, Backend::Cuda), ref({}, Backend::Reference);
    gpu.extract(img);
    ref.extract(img);
    const std::vector<cv::Mat> pg = gpu.pyramid(), pr = ref.pyramid();
    ASSERT_EQ(pg.size(), pr.size());
    for (size_t l = 0; l < pg.size(); ++l) {
      ASSERT_EQ(pg[l].size(), pr[l].size()) << l;
      cv::Mat g = pg[l], r = pr[l];
      g.adjustROI(19, 19, 19, 19);
      r.adjustROI(19, 19, 19, 19);
      EXPECT_EQ(cv::norm(g, r, cv::NORM_INF), 0.0) << "level " << l;
    }
  }
}

// Once pyramid() has been called, the frame graph downloads every frame's pyramid beside the
// later stages (captured again, also after a new image size); each must be that frame's own.
TEST(CudaApi, PyramidOfEveryFrameOnceAsked) {
  ORBGPU_REQUIRE_GPU();
  Extractor gpu({}, Backend::Cuda), ref({}, Backend::Reference);
  const auto expect_same_pyramid = [](const std::vector<cv::Mat>& pg, const std::vector<cv::Mat>& pr, int frame) {
    ASSERT_EQ(pg.size(), pr.size());
    for (size_t l = 0; l < pg.size(); ++l) {
      ASSERT_EQ(pg[l].size(), pr[l].size()) << "frame " << frame << " level " << l;
      cv::Mat g = pg[l], r = pr[l];
      g.adjustROI(19, 19, 19, 19);
      r.adjustROI(19, 19, 19, 19);
      EXPECT_EQ(cv::norm(g, r, cv::NORM_INF), 0.0) << "frame " << frame << " level " << l;
    }
  };
  const cv::Size sizes[] = {{752, 480}, {752, 480}, {752, 480}, {640, 480}, {640, 480}};
  for (int k = 0; k < 5; ++k) {
    const cv::Mat img = textured_image(sizes[k].width, sizes[k].height, 50 + k);
    EXPECT_EQ(first_difference(dump_of(ref.extract(img), img.size()), dump_of(gpu.extract(img), img.size())), "")
        << "frame " << k;
    expect_same_pyramid(gpu.pyramid(), ref.pyramid(), k);
  }
  const cv::Mat left = textured_image(752, 480, 60), right = textured_image(752, 480, 61);
  gpu.extract_stereo(left, right);
  ref.extract_stereo(left, right);
  for (int image = 0; image < 2; ++image) expect_same_pyramid(gpu.stereo_pyramid(image), ref.stereo_pyramid(image), 10 + image);
}

// The quadtree's working arrays in shared memory, in device memory, or split between them by a
// small budget (some levels fit, the large ones do not): the same output. The variables are read
// when an extractor is made.
TEST(CudaApi, QuadtreeMemoryVariantsGiveTheSameOutput) {
  ORBGPU_REQUIRE_GPU();
  struct Variant {
    const char* octree;
    const char* shared_kb;
  };
  const Variant variants[] = {{"shared", nullptr}, {"global", nullptr}, {"shared", "8"}, {"shared", "64"}, {"sequential", nullptr}};
  const cv::Mat images[] = {textured_image(752, 480, 70), textured_image(1241, 376, 71), textured_image(1920, 1080, 72)};
  for (const Variant& v : variants) {
    setenv("ORBGPU_OCTREE", v.octree, 1);
    if (v.shared_kb) setenv("ORBGPU_OCTREE_SHARED_KB", v.shared_kb, 1);
    CudaExtractor gpu;
    unsetenv("ORBGPU_OCTREE");
    unsetenv("ORBGPU_OCTREE_SHARED_KB");
    for (const cv::Mat& img : images)
      EXPECT_EQ(first_difference(reference_dump(img, {0, 0}), dump_of(gpu.extract(img, {0, 0}), img.size())), "")
          << v.octree << " " << (v.shared_kb ? v.shared_kb : "-") << " KiB, " << img.size();
  }
  for (const auto& [name, value] : {std::pair{"ORBGPU_OCTREE", "fast"}, std::pair{"ORBGPU_OCTREE_SHARED_KB", "12x"}}) {
    setenv(name, value, 1);
    EXPECT_THROW(CudaExtractor(), std::invalid_argument) << name << "=" << value;
    unsetenv(name);
  }
}

TEST(CudaApi, TwoExtractorsOnTwoThreadsMatchOne) {
  ORBGPU_REQUIRE_GPU();
  std::vector<cv::Mat> frames;
  for (int i = 0; i < 6; ++i) frames.push_back(textured_image(752, 480, 30 + i));
  std::vector<std::string> expected;
  for (const cv::Mat& f : frames) expected.push_back(reference_dump(f, {0, 0}));
  std::vector<std::string> got[2];
  auto work = [&](int t) {
    CudaExtractor gpu;
    for (int rep = 0; rep < 3; ++rep)
      for (const cv::Mat& f : frames) got[t].push_back(dump_of(gpu.extract(f, {0, 0}), f.size()));
  };
  std::thread t0(work, 0), t1(work, 1);
  t0.join();
  t1.join();
  for (int t = 0; t < 2; ++t)
    for (size_t i = 0; i < got[t].size(); ++i) EXPECT_EQ(first_difference(expected[i % frames.size()], got[t][i]), "") << t << " " << i;
}

TEST(CudaApi, BadDeviceIndexIsACudaError) {
  ORBGPU_REQUIRE_GPU();
  EXPECT_THROW(CudaExtractor({}, 999), CudaError);
}

TEST(CudaApi, NoDeviceIsAClearErrorInsteadOfACrash) {
  if (cuda_available()) GTEST_SKIP() << "a CUDA device is present";
  EXPECT_THROW(CudaExtractor{}, CudaError);
}

}  // namespace
}  // namespace orbgpu::test
