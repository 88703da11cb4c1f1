// On a GPU: random images of many sizes and random configurations, byte-identical to the
// Reference backend.
#include <random>

#include "cuda_test_support.hpp"
#include "support/golden.hpp"
#include "support/random_config.hpp"

namespace orbgpu::test {
namespace {

void expect_same(const ExtractorConfig& config, const cv::Mat& img, LappingArea lap,
                 const std::string& what) {
  Extractor gpu(config, Backend::Cuda), ref(config, Backend::Reference);
  const std::string expected = dump_of(ref.extract(img, lap), img.size());
  const std::string actual = dump_of(gpu.extract(img, lap), img.size());
  EXPECT_EQ(first_difference(expected, actual), "") << what << " (" << img.cols << "x" << img.rows << ")";
}

TEST(CudaRandom, ManySizesDefaultConfig) {
  ORBGPU_REQUIRE_GPU();
  const cv::Size sizes[] = {{67, 67},   {68, 71},   {97, 203},  {203, 97},  {320, 240},
                            {511, 377}, {512, 512}, {640, 480}, {752, 480}, {1241, 376},
                            {1023, 767}, {1920, 1080}, {2047, 1535}, {4096, 4096}};
  int seed = 1;
  for (const cv::Size& s : sizes)
    expect_same(ExtractorConfig{}, textured_image(s.width, s.height, seed++), LappingArea{0, 1000},
                "default config");
}

TEST(CudaRandom, RandomConfigs) {
  ORBGPU_REQUIRE_GPU();
  std::mt19937 rng(20261214);
  for (int i = 0; i < 40; ++i) {
    const ExtractorConfig c = random_config(rng, i, 10);
    const int w = std::uniform_int_distribution<int>(67, 1400)(rng);
    const int h = std::uniform_int_distribution<int>(67, 1100)(rng);
    const LappingArea lap{std::uniform_int_distribution<int>(0, 300)(rng),
                          std::uniform_int_distribution<int>(0, 900)(rng)};
    expect_same(c, textured_image(w, h, 100 + i), lap, "config " + std::to_string(i));
  }
}

TEST(CudaRandom, TooSmallImagesAreRejectedLikeTheReference) {
  ORBGPU_REQUIRE_GPU();
  Extractor gpu({}, Backend::Cuda);
  for (cv::Size s : {cv::Size(1, 1), cv::Size(66, 66), cv::Size(4096, 12)})
    EXPECT_THROW(gpu.extract(textured_image(s.width, s.height, 3)), std::invalid_argument) << s;
}

}  // namespace
}  // namespace orbgpu::test
