// arith::rotate_offset and arith::brief_descriptor against ORB-SLAM3's computeOrbDescriptor
// written out here, for both builds of the reference (algorithm 3.9).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "orbgpu/arith/brief.hpp"
#include "orbgpu/arith/brief_pattern.hpp"
#include "orbgpu/arith/sincos.hpp"
#include "stages/stage_test_support.hpp"

namespace orbgpu::test {
namespace {

std::vector<cv::Point> read_pattern_csv() {
  std::ifstream in(ORBGPU_PATTERN_CSV);
  std::string line;
  std::getline(in, line);  // header
  std::vector<cv::Point> points;
  int x1, y1, x2, y2;
  char comma;
  while (in >> x1 >> comma >> y1 >> comma >> x2 >> comma >> y2) {
    points.emplace_back(x1, y1);
    points.emplace_back(x2, y2);
  }
  return points;
}

const std::vector<cv::Point>& pattern() {
  static const std::vector<cv::Point> points = read_pattern_csv();
  return points;
}

// ORB-SLAM3's computeOrbDescriptor (ORBextractor.cc), with the two ways GCC compiles the
// offsets: every operation rounded, or -march=native's contraction of the x term into an FMA.
void orbslam3_descriptor(const cv::Mat& img, cv::Point centre_pt, float keypoint_angle, bool fused,
                         std::uint8_t* desc) {
  const float factor_pi = static_cast<float>(CV_PI / 180.f);
  const float angle = keypoint_angle * factor_pi;
  const float a = std::cos(angle), b = std::sin(angle);
  const std::uint8_t* center = &img.at<std::uint8_t>(centre_pt.y, centre_pt.x);
  const int step = static_cast<int>(img.step);
  auto value = [&](const cv::Point& p) {
    const float row = fused ? std::fma(static_cast<float>(p.x), b, p.y * a) : p.x * b + p.y * a;
    const float col = fused ? std::fma(static_cast<float>(p.x), a, -(p.y * b)) : p.x * a - p.y * b;
    return static_cast<int>(center[cvRound(row) * step + cvRound(col)]);
  };
  const cv::Point* pat = pattern().data();
  for (int i = 0; i < 32; ++i, pat += 16) {
    int val = 0;
    for (int k = 0; k < 8; ++k) val |= (value(pat[2 * k]) < value(pat[2 * k + 1])) << k;
    desc[i] = static_cast<std::uint8_t>(val);
  }
}

float random_angle(Rng& rng) {
  switch (uniform_int(rng, 0, 5)) {
    case 0: return static_cast<float>(90 * uniform_int(rng, 0, 3));
    case 1: return std::nextafter(360.f, 0.f);
    default: return uniform_float(rng, 0.f, 360.f);
  }
}

TEST(Brief, PatternTableEqualsCsv) {
  ASSERT_EQ(pattern().size(), 2u * arith::kBriefPairs);
  for (int m = 0; m < arith::kBriefPairs; ++m) {
    ASSERT_EQ(arith::kBriefPattern[4 * m + 0], pattern()[2 * m].x) << "pair " << m;
    ASSERT_EQ(arith::kBriefPattern[4 * m + 1], pattern()[2 * m].y) << "pair " << m;
    ASSERT_EQ(arith::kBriefPattern[4 * m + 2], pattern()[2 * m + 1].x) << "pair " << m;
    ASSERT_EQ(arith::kBriefPattern[4 * m + 3], pattern()[2 * m + 1].y) << "pair " << m;
  }
}

TEST(Brief, DegreesToRadiansFactor) {
  EXPECT_EQ(arith::degrees_to_radians(1.f), static_cast<float>(CV_PI / 180.f));
  Rng rng(91);
  for (int i = 0; i < 100000; ++i) {
    const float angle = uniform_float(rng, 0.f, 360.f);
    ASSERT_EQ(arith::degrees_to_radians(angle), angle * static_cast<float>(CV_PI / 180.f));
  }
}

// Separate and Fused offsets, each against its own evaluation here; where they disagree the two
// unrounded values must lie on either side of a rounding boundary (a half-integer).
TEST(Brief, RotatedOffsetsSeparateAndFused) {
  Rng rng(92);
  long long offsets = 0, disagreements = 0;
  auto straddles_half = [](float p, float q) {
    const float lo = std::min(p, q), hi = std::max(p, q);
    const float half = std::ceil(lo - 0.5f) + 0.5f;  // the first half-integer >= lo
    return lo <= half && half <= hi && hi - lo < 1e-4f;
  };
  for (int i = 0; i < 400000; ++i) {
    const float angle = i < 360 ? static_cast<float>(i) : random_angle(rng);
    const arith::SinCos sc = arith::glibc_sincosf(arith::degrees_to_radians(angle));
    const float a = sc.cos, b = sc.sin;
    const int px = uniform_int(rng, -13, 12), py = uniform_int(rng, -13, 12);
    const float x = static_cast<float>(px), y = static_cast<float>(py);
    const float row_sep = x * b + y * a, col_sep = x * a - y * b;
    const float row_fma = std::fma(x, b, y * a), col_fma = std::fma(x, a, -(y * b));
    const arith::RotatedOffset sep = arith::rotate_offset(px, py, a, b, arith::OffsetRounding::Separate);
    const arith::RotatedOffset fus = arith::rotate_offset(px, py, a, b, arith::OffsetRounding::Fused);
    ASSERT_EQ(sep.row, static_cast<int>(std::lrint(row_sep)));
    ASSERT_EQ(sep.col, static_cast<int>(std::lrint(col_sep)));
    ASSERT_EQ(fus.row, static_cast<int>(std::lrint(row_fma)));
    ASSERT_EQ(fus.col, static_cast<int>(std::lrint(col_fma)));
    if (sep.row != fus.row) {
      ++disagreements;
      ASSERT_TRUE(straddles_half(row_sep, row_fma)) << angle << " " << px << "," << py;
      ASSERT_EQ(std::abs(sep.row - fus.row), 1);
    }
    if (sep.col != fus.col) {
      ++disagreements;
      ASSERT_TRUE(straddles_half(col_sep, col_fma)) << angle << " " << px << "," << py;
      ASSERT_EQ(std::abs(sep.col - fus.col), 1);
    }
    offsets += 2;
  }
  RecordProperty("offset_disagreements", static_cast<int>(disagreements));
  EXPECT_EQ(offsets, 800000);
}

TEST(Brief, FusedAndSeparateDisagreeOnKnownOffsets) {
  // Found by a sweep of 2*10^6 random angles (120 of 1.02*10^9 offsets disagree).
  struct Known {
    std::uint32_t angle_bits;
    int px, py;
  };
  for (const Known k : {Known{0x431094f8u, -7, -10}, Known{0x431094f8u, 10, -7}, Known{0x42de462eu, 5, 6},
                        Known{0x42bd3f9du, 5, 6}, Known{0x437b6355u, 12, -9}}) {
    const float angle = arith::bits_to_float(k.angle_bits);
    const arith::SinCos sc = arith::glibc_sincosf(arith::degrees_to_radians(angle));
    const arith::RotatedOffset s = arith::rotate_offset(k.px, k.py, sc.cos, sc.sin, arith::OffsetRounding::Separate);
    const arith::RotatedOffset f = arith::rotate_offset(k.px, k.py, sc.cos, sc.sin, arith::OffsetRounding::Fused);
    EXPECT_TRUE(s.row != f.row || s.col != f.col) << "angle " << angle << " point " << k.px << "," << k.py;
  }
}

TEST(Brief, FusedAndSeparateDisagreeRarely) {
  long long disagreements = 0;
  for (int step = 0; step < 360 * 64; ++step) {
    const float angle = static_cast<float>(step) / 64.f;
    const arith::SinCos sc = arith::glibc_sincosf(arith::degrees_to_radians(angle));
    for (int m = 0; m < 2 * arith::kBriefPairs; ++m) {
      const int px = arith::kBriefPattern[2 * m], py = arith::kBriefPattern[2 * m + 1];
      const arith::RotatedOffset s = arith::rotate_offset(px, py, sc.cos, sc.sin, arith::OffsetRounding::Separate);
      const arith::RotatedOffset f = arith::rotate_offset(px, py, sc.cos, sc.sin, arith::OffsetRounding::Fused);
      disagreements += (s.row != f.row) + (s.col != f.col);
    }
  }
  EXPECT_LT(disagreements, 100);  // of 2.4*10^7 offsets
}

TEST(Brief, DescriptorEqualsOrbSlam3Formula) {
  Rng rng(93);
  int keypoints = 0;
  for (int i = 0; i < 120; ++i) {
    const int w = uniform_int(rng, 37, 400), h = uniform_int(rng, 37, 300);
    const cv::Mat img = random_image(rng, w, h);
    for (int k = 0; k < 200; ++k) {
      // The descriptor reads within radius 18 of the centre.
      const cv::Point c(uniform_int(rng, 18, w - 19), uniform_int(rng, 18, h - 19));
      const float angle = random_angle(rng);
      const arith::SinCos sc = arith::glibc_sincosf(arith::degrees_to_radians(angle));
      for (const bool fused : {false, true}) {
        std::uint8_t expected[32], actual[32];
        orbslam3_descriptor(img, c, angle, fused, expected);
        arith::brief_descriptor(img.ptr<std::uint8_t>(c.y) + c.x, static_cast<int>(img.step), sc.cos, sc.sin,
                                arith::kBriefPattern,
                                fused ? arith::OffsetRounding::Fused : arith::OffsetRounding::Separate, actual);
        ASSERT_EQ(std::vector<std::uint8_t>(expected, expected + 32), std::vector<std::uint8_t>(actual, actual + 32))
            << w << "x" << h << " at (" << c.x << "," << c.y << ") angle " << angle << (fused ? " fused" : "");
      }
      ++keypoints;
    }
  }
  EXPECT_EQ(keypoints, 24000);
}

TEST(Brief, DescriptorOnRealImages) {
  Rng rng(94);
  int images = 0;
  for (const std::string& name : real_image_names()) {
    const cv::Mat img = load_image(name);
    if (img.empty()) continue;
    ++images;
    for (int k = 0; k < 500; ++k) {
      const cv::Point c(uniform_int(rng, 18, img.cols - 19), uniform_int(rng, 18, img.rows - 19));
      const float angle = random_angle(rng);
      const arith::SinCos sc = arith::glibc_sincosf(arith::degrees_to_radians(angle));
      std::uint8_t expected[32], actual[32];
      orbslam3_descriptor(img, c, angle, false, expected);
      arith::brief_descriptor(img.ptr<std::uint8_t>(c.y) + c.x, static_cast<int>(img.step), sc.cos, sc.sin,
                              arith::kBriefPattern, arith::OffsetRounding::Separate, actual);
      ASSERT_EQ(std::vector<std::uint8_t>(expected, expected + 32), std::vector<std::uint8_t>(actual, actual + 32))
          << name << " at (" << c.x << "," << c.y << ") angle " << angle;
    }
  }
  EXPECT_GE(images, 8);
}

}  // namespace
}  // namespace orbgpu::test
