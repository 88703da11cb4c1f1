// Buffer capacities: the kernels check each one before they write and report reaching it as an
// error naming the image. Real inputs cannot reach them (each is a proven bound), so the tests
// shrink a plan's capacity; an adversarial image and a huge nfeatures stay within the bounds.
#include <gtest/gtest.h>

#include "host_kernel_support.hpp"
#include "orbgpu/dump.hpp"
#include "orbgpu/extractor.hpp"
#include "support/synthetic_images.hpp"

namespace orbgpu::test {
namespace {

std::string error_of(cuda::HostKernelPipeline& pipeline, const cv::Mat& img) {
  try {
    pipeline.extract(img);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "<no error>";
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(HostKernelCapacity, ReachingACapacityIsAnErrorNamingTheImage) {
  const cv::Mat img = textured_image(752, 480, 4);
  struct Shrink {
    const char* what;
    void (*adjust)(cuda::FramePlan&);
  };
  const Shrink shrinks[] = {
      {"the FAST survivors of a cell", [](cuda::FramePlan& p) { for (auto& c : p.cells) c.slot_capacity = 1; }},
      {"the keypoints of a pyramid level", [](cuda::FramePlan& p) { p.levels[0].keypoint_capacity = 3; }},
      {"the quadtree's node list", [](cuda::FramePlan& p) { p.levels[0].pass_capacity = 8; }},
  };
  for (const KernelRun& run : {kForward, kReverse}) {
    for (const Shrink& s : shrinks) {
      cuda::HostKernelPipeline pipeline = make_pipeline(ExtractorConfig{}, run);
      pipeline.adjust_plans(s.adjust);
      const std::string message = error_of(pipeline, img);
      EXPECT_TRUE(contains(message, s.what)) << run.name << ": " << message;
      EXPECT_TRUE(contains(message, "of image 0 (752x480) exceeded the planned capacity")) << message;
      // The next plan is whole again and the pipeline is unharmed.
      pipeline.adjust_plans(nullptr);
      Extractor ref(ExtractorConfig{}, Backend::Reference);
      EXPECT_EQ(format_dump(pipeline.extract(img), img.size()), format_dump(ref.extract(img), img.size())) << s.what;
    }
  }
}

// The worst cases for the bounds: a checkerboard of single bright pixels (the most FAST
// survivors a cell can hold, one per 2x2), and nfeatures far beyond the candidates.
TEST(HostKernelCapacity, AdversarialImagesAndHugeBudgetsStayWithinTheBounds) {
  cv::Mat dots(376, 1241, CV_8UC1, cv::Scalar(0));
  for (int y = 0; y < dots.rows; y += 2)
    for (int x = (y / 2) % 2; x < dots.cols; x += 2) dots.at<std::uint8_t>(y, x) = 255;
  ExtractorConfig huge;
  huge.nfeatures = 200000;
  huge.ini_th_fast = 1;
  huge.min_th_fast = 1;
  for (const cv::Mat& img : {dots, textured_image(1241, 376, 8)})
    for (const ExtractorConfig& c : {ExtractorConfig{}, huge}) {
      cuda::HostKernelPipeline pipeline(c);
      Extractor ref(c, Backend::Reference);
      EXPECT_EQ(format_dump(pipeline.extract(img), img.size()), format_dump(ref.extract(img), img.size()))
          << "nfeatures " << c.nfeatures;
    }
}

}  // namespace
}  // namespace orbgpu::test
