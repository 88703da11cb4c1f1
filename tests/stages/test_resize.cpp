// portable::downscale against cv::resize(INTER_LINEAR), bit for bit (algorithm 3.2.2).
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "orbgpu/arith/resize.hpp"
#include "orbgpu/scale_tables.hpp"
#include "portable/portable_stages.hpp"
#include "stages/stage_test_support.hpp"
#include "support/imgcodecs_decoder.hpp"

namespace orbgpu::test {
namespace {

std::string downscale_difference(const cv::Mat& src, cv::Size dst_size) {
  cv::Mat expected;
  cv::resize(src, expected, dst_size, 0, 0, cv::INTER_LINEAR);
  cv::Mat actual(dst_size, CV_8UC1);
  portable::downscale(src, actual);
  return image_difference(expected, actual);
}

std::string describe(cv::Size from, cv::Size to) {
  return std::to_string(from.width) + "x" + std::to_string(from.height) + " -> " +
         std::to_string(to.width) + "x" + std::to_string(to.height);
}

// Level l is made from level l-1 with the level sizes of ORB-SLAM3 (algorithm 3.2.1).
int check_pyramid_chain(const cv::Mat& input, float scale_factor, int nlevels) {
  ExtractorConfig config;
  config.scale_factor = scale_factor;
  config.nlevels = nlevels;
  const ScaleTables tables = ScaleTables::compute(config);
  cv::Mat level = input;
  int steps = 0;
  for (int l = 1; l < nlevels; ++l) {
    const cv::Size size = tables.level_size(input.size(), l);
    if (size.width < 1 || size.height < 1) break;
    cv::Mat next;
    cv::resize(level, next, size, 0, 0, cv::INTER_LINEAR);
    cv::Mat actual(size, CV_8UC1);
    portable::downscale(level, actual);
    EXPECT_EQ(image_difference(next, actual), "")
        << "scale " << scale_factor << " level " << l << ": " << describe(level.size(), size);
    level = next;
    ++steps;
  }
  return steps;
}

TEST(Resize, PyramidChainsOfRandomSizes) {
  Rng rng(20240501);
  int steps = 0;
  for (const float factor : {1.2f, 1.3f, 1.5f}) {
    for (int i = 0; i < 24; ++i) {
      const int w = uniform_int(rng, 67, i < 4 ? 2000 : 900);
      const int h = uniform_int(rng, 67, i < 4 ? 2000 : 900);
      steps += check_pyramid_chain(random_image(rng, w, h), factor, 12);
    }
  }
  EXPECT_EQ(steps, 3 * 24 * 11);
}

TEST(Resize, PyramidChainsOfEveryWidthFrom67To400) {
  // Every width (and height = width - 1) once per factor, on narrow strips to stay fast.
  Rng rng(77);
  for (const float factor : {1.2f, 1.3f, 1.5f})
    for (int w = 67; w <= 400; ++w) {
      check_pyramid_chain(random_image(rng, w, 9), factor, 8);
      check_pyramid_chain(random_image(rng, 9, w - 1), factor, 8);
    }
}

TEST(Resize, PyramidChainsOfRealImages) {
  int images = 0;
  for (const std::string& name : real_image_names()) {
    const cv::Mat img = load_image(name);
    if (img.empty()) continue;
    ++images;
    for (const float factor : {1.2f, 1.3f, 1.5f}) check_pyramid_chain(img, factor, 8);
  }
  EXPECT_GE(images, 8) << "sample images missing from " << image_dir();
}

TEST(Resize, RandomDownscales) {
  Rng rng(4242);
  for (int i = 0; i < 3000; ++i) {
    const int W = uniform_int(rng, 1, i < 100 ? 1200 : 300);
    const int H = uniform_int(rng, 1, i < 100 ? 1200 : 300);
    const int w = uniform_int(rng, 1, W), h = uniform_int(rng, 1, H);
    const cv::Mat src = random_image(rng, W, H);
    ASSERT_EQ(downscale_difference(src, {w, h}), "") << describe({W, H}, {w, h});
  }
}

TEST(Resize, OneAxisUnchanged) {
  Rng rng(99);
  for (int i = 0; i < 600; ++i) {
    const int W = uniform_int(rng, 1, 400), H = uniform_int(rng, 1, 400);
    const cv::Mat src = random_image(rng, W, H);
    const cv::Size same_width{W, uniform_int(rng, 1, H)};
    const cv::Size same_height{uniform_int(rng, 1, W), H};
    ASSERT_EQ(downscale_difference(src, same_width), "") << describe({W, H}, same_width);
    ASSERT_EQ(downscale_difference(src, same_height), "") << describe({W, H}, same_height);
  }
}

TEST(Resize, EveryTinyDownscale) {
  Rng rng(5);
  int cases = 0;
  for (int W = 1; W <= 9; ++W)
    for (int H = 1; H <= 9; ++H)
      for (int w = 1; w <= W; ++w)
        for (int h = 1; h <= H; ++h)
          for (int rep = 0; rep < 3; ++rep) {
            const cv::Mat src = random_image(rng, W, H);
            ASSERT_EQ(downscale_difference(src, {w, h}), "") << describe({W, H}, {w, h});
            ++cases;
          }
  EXPECT_EQ(cases, 3 * 45 * 45);
}

TEST(Resize, LongThinImages) {
  Rng rng(6);
  for (int i = 0; i < 200; ++i) {
    const int n = uniform_int(rng, 2, 3000);
    const int m = uniform_int(rng, 1, n);
    const int thin = uniform_int(rng, 1, 3);
    const cv::Mat wide = random_image(rng, n, thin);
    ASSERT_EQ(downscale_difference(wide, {m, uniform_int(rng, 1, thin)}), "") << n << "x" << thin;
    const cv::Mat tall = random_image(rng, thin, n);
    ASSERT_EQ(downscale_difference(tall, {uniform_int(rng, 1, thin), m}), "") << thin << "x" << n;
  }
}

TEST(Resize, ExactHalvingTakesTheAreaPath) {
  Rng rng(7);
  for (int i = 0; i < 400; ++i) {
    const int w = uniform_int(rng, 1, i < 20 ? 700 : 150), h = uniform_int(rng, 1, i < 20 ? 700 : 150);
    const cv::Mat src = random_image(rng, 2 * w, 2 * h);
    ASSERT_EQ(arith::resize_kind(2 * w, 2 * h, w, h), arith::ResizeKind::Area2x);
    ASSERT_EQ(downscale_difference(src, {w, h}), "") << describe({2 * w, 2 * h}, {w, h});
  }
}

TEST(Resize, NearHalvingStaysBilinear) {
  // Odd sources halved with floor or ceil, and halving on one axis only: not the area path.
  Rng rng(8);
  for (int i = 0; i < 400; ++i) {
    const int w = uniform_int(rng, 1, 150), h = uniform_int(rng, 1, 150);
    const cv::Mat odd = random_image(rng, 2 * w + 1, 2 * h + 1);
    for (const cv::Size to : {cv::Size{w, h}, cv::Size{w + 1, h + 1}, cv::Size{w, h + 1}}) {
      ASSERT_NE(arith::resize_kind(odd.cols, odd.rows, to.width, to.height), arith::ResizeKind::Area2x);
      ASSERT_EQ(downscale_difference(odd, to), "") << describe(odd.size(), to);
    }
    const cv::Mat even = random_image(rng, 2 * w, 2 * h + 1);
    ASSERT_EQ(downscale_difference(even, {w, h}), "") << describe(even.size(), {w, h});
    ASSERT_EQ(downscale_difference(even, {w, 2 * h + 1}), "") << describe(even.size(), {w, 2 * h + 1});
  }
}

TEST(Resize, RoiSourceAndExtremePixels) {
  Rng rng(9);
  for (int i = 0; i < 300; ++i) {
    const int W = uniform_int(rng, 2, 200), H = uniform_int(rng, 2, 200);
    cv::Mat parent = random_image(rng, W + 20, H + 20);
    if (i % 3 == 0) parent.setTo(255);  // saturated sums
    if (i % 3 == 1)
      for (auto it = parent.begin<std::uint8_t>(); it != parent.end<std::uint8_t>(); ++it)
        *it = static_cast<std::uint8_t>(uniform_int(rng, 250, 255));
    const cv::Mat src = parent(cv::Rect(uniform_int(rng, 0, 20), uniform_int(rng, 0, 20), W, H));
    const cv::Size to{uniform_int(rng, 1, W), uniform_int(rng, 1, H)};
    ASSERT_EQ(downscale_difference(src, to), "") << describe({W, H}, to);
  }
}

TEST(Resize, SameSizeCopies) {
  Rng rng(10);
  for (int i = 0; i < 50; ++i) {
    const int W = uniform_int(rng, 1, 300), H = uniform_int(rng, 1, 300);
    ASSERT_EQ(downscale_difference(random_image(rng, W, H), {W, H}), "");
  }
}

TEST(Resize, RejectsUpscaling) {
  const cv::Mat src(10, 10, CV_8UC1, cv::Scalar(1));
  cv::Mat dst(11, 10, CV_8UC1);
  EXPECT_THROW(portable::downscale(src, dst), std::invalid_argument);
}

}  // namespace
}  // namespace orbgpu::test
