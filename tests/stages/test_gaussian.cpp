// portable::gaussian_blur against cv::GaussianBlur(7x7, sigma 2, BORDER_REFLECT_101), and
// arith::gauss_pixel against the whole-image result (algorithm 3.8).
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "orbgpu/arith/gaussian.hpp"
#include "portable/portable_stages.hpp"
#include "stages/stage_test_support.hpp"

namespace orbgpu::test {
namespace {

cv::Mat opencv_blur(const cv::Mat& src) {
  cv::Mat dst;
  cv::GaussianBlur(src, dst, cv::Size(7, 7), 2, 2, cv::BORDER_REFLECT_101);
  return dst;
}

cv::Mat portable_blur(const cv::Mat& src) {
  cv::Mat dst;
  portable::gaussian_blur(src, dst);
  return dst;
}

// gauss_pixel at every pixel of small images, at a random sample plus the frame of large ones.
std::string pixel_difference(Rng& rng, const cv::Mat& src, const cv::Mat& blurred) {
  const int pitch = static_cast<int>(src.step);
  auto check = [&](int x, int y) -> std::string {
    const int v = arith::gauss_pixel(src.data, pitch, src.cols, src.rows, x, y);
    if (v == blurred.at<std::uint8_t>(y, x)) return {};
    return "gauss_pixel(" + std::to_string(x) + "," + std::to_string(y) + ") = " + std::to_string(v) +
           ", image has " + std::to_string(blurred.at<std::uint8_t>(y, x));
  };
  const bool small = src.total() <= 4096;
  for (int y = 0; y < src.rows; ++y)
    for (int x = 0; x < src.cols; ++x) {
      const bool frame = x < 4 || y < 4 || x >= src.cols - 4 || y >= src.rows - 4;
      if (!small && !frame && uniform_int(rng, 0, 63) != 0) continue;
      const std::string d = check(x, y);
      if (!d.empty()) return d;
    }
  return {};
}

TEST(Gaussian, EveryTinySize) {
  Rng rng(41);
  int cases = 0;
  for (int w = 1; w <= 16; ++w)
    for (int h = 1; h <= 16; ++h)
      for (int rep = 0; rep < 4; ++rep) {
        const cv::Mat src = random_image(rng, w, h);
        const cv::Mat actual = portable_blur(src);
        ASSERT_EQ(image_difference(opencv_blur(src), actual), "") << w << "x" << h;
        ASSERT_EQ(pixel_difference(rng, src, actual), "") << w << "x" << h;
        ++cases;
      }
  EXPECT_EQ(cases, 1024);
}

TEST(Gaussian, LinesAndRandomSizes) {
  Rng rng(42);
  for (int i = 0; i < 400; ++i) {
    const int n = uniform_int(rng, 1, 2000);
    for (const cv::Size size : {cv::Size{n, 1}, cv::Size{1, n}, cv::Size{n, 2}, cv::Size{3, n}}) {
      const cv::Mat src = random_image(rng, size.width, size.height);
      ASSERT_EQ(image_difference(opencv_blur(src), portable_blur(src)), "") << size.width << "x" << size.height;
    }
  }
  for (int i = 0; i < 1500; ++i) {
    const int w = uniform_int(rng, 1, i < 30 ? 1000 : 200), h = uniform_int(rng, 1, i < 30 ? 800 : 200);
    const cv::Mat src = random_image(rng, w, h);
    const cv::Mat actual = portable_blur(src);
    ASSERT_EQ(image_difference(opencv_blur(src), actual), "") << w << "x" << h;
    ASSERT_EQ(pixel_difference(rng, src, actual), "") << w << "x" << h;
  }
  const cv::Mat large = random_image(rng, 1000, 800, Texture::Noise);
  ASSERT_EQ(image_difference(opencv_blur(large), portable_blur(large)), "");
}

TEST(Gaussian, ExtremeValues) {
  Rng rng(43);
  for (int i = 0; i < 200; ++i) {
    const int w = uniform_int(rng, 1, 120), h = uniform_int(rng, 1, 120);
    cv::Mat src(h, w, CV_8UC1);
    for (auto it = src.begin<std::uint8_t>(); it != src.end<std::uint8_t>(); ++it)
      *it = static_cast<std::uint8_t>(i % 2 ? 255 : uniform_int(rng, 0, 1) * 255);
    ASSERT_EQ(image_difference(opencv_blur(src), portable_blur(src)), "") << w << "x" << h;
  }
}

TEST(Gaussian, RealImages) {
  Rng rng(44);
  int images = 0;
  for (const std::string& name : real_image_names()) {
    const cv::Mat img = load_image(name);
    if (img.empty()) continue;
    ++images;
    const cv::Mat actual = portable_blur(img);
    ASSERT_EQ(image_difference(opencv_blur(img), actual), "") << name;
    ASSERT_EQ(pixel_difference(rng, img, actual), "") << name;
  }
  EXPECT_GE(images, 8);
}

}  // namespace
}  // namespace orbgpu::test
