#pragma once
// Shared helpers of the stage tests: fixed-seed random images of several textures, real
// sample images, and a readable first-difference report for two images.
#include <cstdint>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "support/test_images.hpp"

namespace orbgpu::test {

using Rng = std::mt19937;

inline int uniform_int(Rng& rng, int lo, int hi) {  // inclusive
  return std::uniform_int_distribution<int>(lo, hi)(rng);
}

inline float uniform_float(Rng& rng, float lo, float hi) {
  return std::uniform_real_distribution<float>(lo, hi)(rng);
}

enum class Texture {
  Noise,      // uniform 0..255
  FewLevels,  // 2..4 grey levels: many equal FAST scores
  Blocky,     // random constant blocks of 1..12 pixels
  Binary,     // two random grey levels per pixel
  Smooth,     // blurred noise with gradients: corners of varied strength
  Flat,       // one grey level, a few random dots
};
inline constexpr int kTextureCount = 6;

inline cv::Mat random_image(Rng& rng, int w, int h, Texture texture) {
  cv::Mat img(h, w, CV_8UC1);
  switch (texture) {
    case Texture::Noise:
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) img.at<std::uint8_t>(y, x) = static_cast<std::uint8_t>(uniform_int(rng, 0, 255));
      break;
    case Texture::FewLevels: {
      const int n = uniform_int(rng, 2, 4);
      std::vector<int> levels(n);
      for (int& l : levels) l = uniform_int(rng, 0, 255);
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
          img.at<std::uint8_t>(y, x) = static_cast<std::uint8_t>(levels[uniform_int(rng, 0, n - 1)]);
      break;
    }
    case Texture::Blocky: {
      const int bs = uniform_int(rng, 1, 12);
      const int bw = (w + bs - 1) / bs, bh = (h + bs - 1) / bs;
      std::vector<std::uint8_t> blocks(static_cast<size_t>(bw) * bh);
      for (auto& b : blocks) b = static_cast<std::uint8_t>(uniform_int(rng, 0, 255));
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) img.at<std::uint8_t>(y, x) = blocks[(y / bs) * bw + x / bs];
      break;
    }
    case Texture::Binary: {
      const int lo = uniform_int(rng, 0, 200), hi = uniform_int(rng, lo + 1, 255);
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) img.at<std::uint8_t>(y, x) = static_cast<std::uint8_t>(uniform_int(rng, 0, 1) ? hi : lo);
      break;
    }
    case Texture::Smooth: {
      cv::Mat noise(h, w, CV_32FC1);
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) noise.at<float>(y, x) = uniform_float(rng, 0.f, 255.f);
      const double sigma = uniform_float(rng, 0.5f, 3.f);
      cv::GaussianBlur(noise, noise, cv::Size(0, 0), sigma);
      const float gx = uniform_float(rng, -0.3f, 0.3f), gy = uniform_float(rng, -0.3f, 0.3f);
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
          const float v = 128.f + (noise.at<float>(y, x) - 128.f) * 4.f + gx * x + gy * y;
          img.at<std::uint8_t>(y, x) = cv::saturate_cast<std::uint8_t>(v);
        }
      break;
    }
    case Texture::Flat: {
      img.setTo(uniform_int(rng, 0, 255));
      const int dots = uniform_int(rng, 0, 1 + w * h / 50);
      for (int i = 0; i < dots; ++i)
        img.at<std::uint8_t>(uniform_int(rng, 0, h - 1), uniform_int(rng, 0, w - 1)) =
            static_cast<std::uint8_t>(uniform_int(rng, 0, 255));
      break;
    }
  }
  return img;
}

inline cv::Mat random_image(Rng& rng, int w, int h) {
  return random_image(rng, w, h, static_cast<Texture>(uniform_int(rng, 0, kTextureCount - 1)));
}

// A few of the opencv-doc samples the golden dumps use, of various sizes and content.
inline const std::vector<std::string>& real_image_names() {
  static const std::vector<std::string> names = {"baboon", "building", "chessboard", "fruits",
                                                 "graf1",  "left01",   "messi5",     "sudoku",
                                                 "box_in_scene", "starry_night"};
  return names;
}

// Empty when a and b have the same size, type and pixels; else where they first differ.
inline std::string image_difference(const cv::Mat& expected, const cv::Mat& actual) {
  std::ostringstream os;
  if (expected.size() != actual.size() || expected.type() != actual.type()) {
    os << "size/type " << expected.cols << "x" << expected.rows << "/" << expected.type() << " vs "
       << actual.cols << "x" << actual.rows << "/" << actual.type();
    return os.str();
  }
  int count = 0;
  for (int y = 0; y < expected.rows; ++y)
    for (int x = 0; x < expected.cols; ++x) {
      const int e = expected.at<std::uint8_t>(y, x), a = actual.at<std::uint8_t>(y, x);
      if (e == a) continue;
      if (count++ == 0) os << "first at (x=" << x << ", y=" << y << "): expected " << e << ", got " << a;
    }
  if (count > 0) os << "; " << count << " pixels differ";
  return os.str();
}

}  // namespace orbgpu::test
