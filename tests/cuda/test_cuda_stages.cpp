// On a GPU: the pipeline's intermediate buffers, stage by stage, against the same stages
// computed on the host, so a mismatch names the first stage that differs.
#include "cuda/stage_profile.hpp"
#include "cuda_test_support.hpp"
#include "support/pipeline_stages.hpp"
#include "support/test_images.hpp"

namespace orbgpu::test {
namespace {

void check_stages(const cv::Mat& img, const ExtractorConfig& config) {
  CudaExtractor gpu(config);
  gpu.extract(img);
  expect_stages_match_host(img, config, gpu.pyramid(), snapshot_pipeline(gpu));
}

TEST(CudaStages, TexturedImage) {
  ORBGPU_REQUIRE_GPU();
  check_stages(textured_image(752, 480, 10), ExtractorConfig{});
}

TEST(CudaStages, GoldenImage) {
  ORBGPU_REQUIRE_GPU();
  const cv::Mat img = load_image("graf1");
  if (img.empty()) GTEST_SKIP() << "graf1 not in " << image_dir();
  check_stages(img, ExtractorConfig{2000, 1.2f, 8, 20, 7});
}

}  // namespace
}  // namespace orbgpu::test
