// Which backend and offset rounding the adapter picks: constructor option, then the
// environment (ORBGPU_BACKEND, ORBGPU_FUSED_OFFSETS), then the machine.
#include <gtest/gtest.h>

#include "adapter_support.hpp"
#include "support/golden.hpp"
#include "support/test_images.hpp"

namespace orbgpu::test {
namespace {

using ORB_SLAM3::ORBextractor;
using ORB_SLAM3::ORBextractorBackend;
using ORB_SLAM3::ORBextractorOffsets;
using ORB_SLAM3::ORBextractorOptions;

ORBextractor make_default(const ORBextractorOptions& options = ORBextractorOptions()) {
  return ORBextractor(1200, 1.2f, 8, 20, 7, options);
}

ORBextractorOptions with_offsets(ORBextractorOffsets offsets) {
  ORBextractorOptions options;
  options.offsets = offsets;
  return options;
}

// The construction log, captured from stderr.
std::string construction_log(const ORBextractorOptions& options = ORBextractorOptions()) {
  ::testing::internal::CaptureStderr();
  make_default(options);
  return ::testing::internal::GetCapturedStderr();
}

TEST(AdapterBackend, AutoUsesCudaOnlyWhereAvailable) {
  const ScopedEnv backend("ORBGPU_BACKEND", std::nullopt);
  const ScopedEnv fused("ORBGPU_FUSED_OFFSETS", std::nullopt);
  const ORBextractorBackend expected =
      cuda_available() ? ORBextractorBackend::Cuda : ORBextractorBackend::Reference;
  EXPECT_EQ(make_default().GetBackend(), expected);
  EXPECT_EQ(make_default().GetOffsets(), ORBextractorOffsets::Separate);
  const std::string log = construction_log();
  EXPECT_EQ(log, cuda_available()
                     ? "orbgpu: ORBextractor using the cuda backend (CUDA device found)\n"
                     : "orbgpu: ORBextractor using the reference backend (no CUDA device)\n");
}

TEST(AdapterBackend, EnvironmentForcesReference) {
  const ScopedEnv env("ORBGPU_BACKEND", "reference");
  EXPECT_EQ(make_default().GetBackend(), ORBextractorBackend::Reference);
  EXPECT_NE(construction_log().find("using the reference backend (forced by ORBGPU_BACKEND="),
            std::string::npos);
}

TEST(AdapterBackend, EnvironmentForcesPortableAndItMatchesTheGoldenDump) {
  const cv::Mat img = load_image("aloeL");
  ASSERT_FALSE(img.empty()) << "sample image not found in " << image_dir();
  const ScopedEnv env("ORBGPU_BACKEND", "portable");
  ORBextractor adapter = make_default();
  EXPECT_EQ(adapter.GetBackend(), ORBextractorBackend::Portable);
  std::vector<cv::KeyPoint> keypoints;
  cv::Mat descriptors;
  std::vector<int> lapping = {0, 0};
  const int mono = adapter(img, cv::Mat(), keypoints, descriptors, lapping);
  EXPECT_EQ(first_difference(read_file(golden_path("stereo", "aloeL")),
                             adapter_dump(keypoints, descriptors, mono, img.size())),
            "");
}

TEST(AdapterBackend, EnvironmentIsCaseInsensitiveAndEmptyMeansUnset) {
  {
    const ScopedEnv env("ORBGPU_BACKEND", "Portable");
    EXPECT_EQ(make_default().GetBackend(), ORBextractorBackend::Portable);
  }
  if (!cuda_available()) {
    const ScopedEnv env("ORBGPU_BACKEND", "");
    EXPECT_EQ(make_default().GetBackend(), ORBextractorBackend::Reference);
  }
}

TEST(AdapterBackend, UnknownEnvironmentValueThrows) {
  const ScopedEnv env("ORBGPU_BACKEND", "vulkan");
  EXPECT_THROW(make_default(), std::invalid_argument);
}

TEST(AdapterBackend, ConstructorOptionWinsOverEnvironment) {
  const ScopedEnv env("ORBGPU_BACKEND", "portable");
  EXPECT_EQ(ORBextractor(1200, 1.2f, 8, 20, 7, ORBextractorBackend::Reference).GetBackend(),
            ORBextractorBackend::Reference);
}

TEST(AdapterBackend, ForcingCudaWithoutGpuThrows) {
  if (cuda_available()) GTEST_SKIP() << "a CUDA device is usable here";
  {
    const ScopedEnv env("ORBGPU_BACKEND", "cuda");
    EXPECT_THROW(make_default(), std::runtime_error);
  }
  try {
    ORBextractor(1200, 1.2f, 8, 20, 7, ORBextractorBackend::Cuda);
    ADD_FAILURE() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("cuda backend was forced"), std::string::npos)
        << e.what();
  }
}

TEST(AdapterBackend, ForcingCudaWithGpuUsesIt) {
  if (!cuda_available()) GTEST_SKIP() << kNoCuda;
  const ScopedEnv env("ORBGPU_BACKEND", "cuda");
  EXPECT_EQ(make_default().GetBackend(), ORBextractorBackend::Cuda);
}

TEST(AdapterOffsets, EnvironmentAndOptionSelectFusedRounding) {
  {
    const ScopedEnv env("ORBGPU_FUSED_OFFSETS", "1");
    EXPECT_EQ(make_default().GetOffsets(), ORBextractorOffsets::Fused);
    EXPECT_NE(construction_log().find(", fused BRIEF offsets)"), std::string::npos);
    // The option wins over the environment.
    EXPECT_EQ(make_default(with_offsets(ORBextractorOffsets::Separate)).GetOffsets(),
              ORBextractorOffsets::Separate);
  }
  {
    const ScopedEnv env("ORBGPU_FUSED_OFFSETS", "0");
    EXPECT_EQ(make_default().GetOffsets(), ORBextractorOffsets::Separate);
    EXPECT_EQ(make_default(with_offsets(ORBextractorOffsets::Fused)).GetOffsets(),
              ORBextractorOffsets::Fused);
  }
  const ScopedEnv env("ORBGPU_FUSED_OFFSETS", "yes");
  EXPECT_THROW(make_default(), std::invalid_argument);
}

TEST(AdapterOffsets, FusedOutputEqualsOrbgpuFused) {
  const cv::Mat img = load_image("left01");
  ASSERT_FALSE(img.empty()) << "sample image not found in " << image_dir();
  const ScopedEnv env("ORBGPU_FUSED_OFFSETS", "1");
  ORBextractorOptions options;
  options.backend = ORBextractorBackend::Reference;
  ORBextractor adapter = make_default(options);
  std::vector<cv::KeyPoint> keypoints;
  cv::Mat descriptors;
  std::vector<int> lapping = {0, 1000};
  const int mono = adapter(img, cv::Mat(), keypoints, descriptors, lapping);

  ExtractorConfig config;
  config.rounding = DescriptorRounding::Fused;
  Extractor fused(config, Backend::Reference);
  EXPECT_EQ(first_difference(format_dump(fused.extract(img, LappingArea::monocular()),
                                         img.size()),
                             adapter_dump(keypoints, descriptors, mono, img.size())),
            "");
}

}  // namespace
}  // namespace orbgpu::test
