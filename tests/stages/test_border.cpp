// portable::make_border against cv::copyMakeBorder(BORDER_REFLECT_101 [| BORDER_ISOLATED]).
#include <gtest/gtest.h>

#include "orbgpu/arith/border.hpp"
#include "portable/portable_stages.hpp"
#include "stages/stage_test_support.hpp"

namespace orbgpu::test {
namespace {

std::string border_difference(const cv::Mat& source, int border, bool isolated) {
  cv::Mat expected;
  const int type = cv::BORDER_REFLECT_101 | (isolated ? cv::BORDER_ISOLATED : 0);
  cv::copyMakeBorder(source, expected, border, border, border, border, type);
  cv::Mat actual(source.rows + 2 * border, source.cols + 2 * border, CV_8UC1, cv::Scalar(7));
  portable::make_border(source, actual, border, isolated);
  return image_difference(expected, actual);
}

TEST(Border, Reflect101IndexMatchesOpenCV) {
  for (int n = 1; n <= 40; ++n)
    for (int i = -120; i < 120; ++i)
      ASSERT_EQ(arith::reflect101(i, n), cv::borderInterpolate(i, n, cv::BORDER_REFLECT_101))
          << "i=" << i << " n=" << n;
}

TEST(Border, StandaloneImages) {
  Rng rng(11);
  int cases = 0;
  for (int w = 1; w <= 12; ++w)
    for (int h = 1; h <= 12; ++h)
      for (const int border : {0, 1, 2, 5, 19, 30})
        for (const bool isolated : {false, true}) {
          ASSERT_EQ(border_difference(random_image(rng, w, h, Texture::Noise), border, isolated), "")
              << w << "x" << h << " border " << border << " isolated " << isolated;
          ++cases;
        }
  for (int i = 0; i < 300; ++i) {
    const int w = uniform_int(rng, 1, 700), h = uniform_int(rng, 1, 500);
    const int border = uniform_int(rng, 0, 40);
    ASSERT_EQ(border_difference(random_image(rng, w, h, Texture::Noise), border, i % 2 == 0), "")
        << w << "x" << h << " border " << border;
    ++cases;
  }
  EXPECT_EQ(cases, 144 * 12 + 300);
}

// Sub-views take their parent's real neighbours unless isolated, and reflect beyond them.
TEST(Border, RoisInsideAParent) {
  Rng rng(12);
  int cases = 0;
  for (int i = 0; i < 3000; ++i) {
    const int pw = uniform_int(rng, 1, i < 100 ? 800 : 120), ph = uniform_int(rng, 1, i < 100 ? 600 : 120);
    const cv::Mat parent = random_image(rng, pw, ph, Texture::Noise);
    const int w = uniform_int(rng, 1, pw), h = uniform_int(rng, 1, ph);
    // Offsets biased towards the parent's edges: touching, near and far.
    auto offset = [&](int room) {
      switch (uniform_int(rng, 0, 3)) {
        case 0: return 0;
        case 1: return room;
        case 2: return std::min(room, uniform_int(rng, 0, 3));
        default: return uniform_int(rng, 0, room);
      }
    };
    const int x = offset(pw - w), y = offset(ph - h);
    const cv::Mat roi = parent(cv::Rect(x, y, w, h));
    const int border = uniform_int(rng, 0, 1) ? 19 : uniform_int(rng, 0, 45);
    for (const bool isolated : {false, true}) {
      ASSERT_EQ(border_difference(roi, border, isolated), "")
          << "roi " << w << "x" << h << " at (" << x << "," << y << ") of " << pw << "x" << ph
          << " border " << border << " isolated " << isolated;
      ++cases;
    }
  }
  EXPECT_EQ(cases, 6000);
}

TEST(Border, RealImageRois) {
  Rng rng(13);
  int images = 0;
  for (const std::string& name : real_image_names()) {
    const cv::Mat img = load_image(name);
    if (img.empty()) continue;
    ++images;
    for (int i = 0; i < 10; ++i) {
      const int w = uniform_int(rng, 1, img.cols), h = uniform_int(rng, 1, img.rows);
      const cv::Mat roi = img(cv::Rect(uniform_int(rng, 0, img.cols - w), uniform_int(rng, 0, img.rows - h), w, h));
      for (const bool isolated : {false, true}) ASSERT_EQ(border_difference(roi, 19, isolated), "") << name;
    }
    ASSERT_EQ(border_difference(img, 19, false), "") << name;
  }
  EXPECT_GE(images, 8);
}

// ORB-SLAM3 fills the frame of an upper level in place: the source is the interior of the
// destination itself.
TEST(Border, InPlaceInteriorIsolated) {
  Rng rng(14);
  for (int i = 0; i < 300; ++i) {
    const int w = uniform_int(rng, 1, 300), h = uniform_int(rng, 1, 300);
    const int border = uniform_int(rng, 0, 1) ? 19 : uniform_int(rng, 0, 30);
    const cv::Mat content = random_image(rng, w, h, Texture::Noise);
    const cv::Mat garbage = random_image(rng, w + 2 * border, h + 2 * border, Texture::Noise);

    cv::Mat expected = garbage.clone();
    content.copyTo(expected(cv::Rect(border, border, w, h)));
    cv::Mat expected_interior = expected(cv::Rect(border, border, w, h));
    cv::copyMakeBorder(expected_interior, expected, border, border, border, border,
                       cv::BORDER_REFLECT_101 | cv::BORDER_ISOLATED);

    cv::Mat actual = garbage.clone();
    content.copyTo(actual(cv::Rect(border, border, w, h)));
    const cv::Mat actual_interior = actual(cv::Rect(border, border, w, h));
    portable::make_border(actual_interior, actual, border, true);
    ASSERT_EQ(image_difference(expected, actual), "") << w << "x" << h << " border " << border;
  }
}

}  // namespace
}  // namespace orbgpu::test
