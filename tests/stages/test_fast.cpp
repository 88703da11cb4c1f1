// portable::fast_window against cv::FAST(window, kps, t, true): the same keypoints, scores and
// order (algorithm 3.4); and arith::fast_score against a brute-force segment test.
#include <gtest/gtest.h>

#include <tuple>

#include <opencv2/features2d.hpp>

#include "orbgpu/arith/fast.hpp"
#include "portable/portable_stages.hpp"
#include "stages/stage_test_support.hpp"

namespace orbgpu::test {
namespace {

std::string fast_difference(const cv::Mat& window, int threshold) {
  std::vector<cv::KeyPoint> expected;
  cv::FAST(window, expected, threshold, true);
  std::vector<arith::Candidate> actual;
  portable::fast_window(window, threshold, actual);
  std::ostringstream os;
  if (expected.size() != actual.size())
    os << "count " << expected.size() << " vs " << actual.size() << "; ";
  const size_t n = std::min(expected.size(), actual.size());
  for (size_t i = 0; i < n; ++i) {
    const cv::KeyPoint& e = expected[i];
    const arith::Candidate& a = actual[i];
    if (e.pt.x != a.x || e.pt.y != a.y || e.response != a.response) {
      os << "entry " << i << ": expected (" << e.pt.x << "," << e.pt.y << "," << e.response
         << ") got (" << a.x << "," << a.y << "," << a.response << ")";
      break;
    }
  }
  return os.str();
}

// Thresholds ExtractorConfig accepts. Outside [0, 255] cv::FAST itself is inconsistent in
// OpenCV 4.6: its SIMD columns test against (uchar)threshold, taken before the clamp, while the
// scalar tail uses the clamped value; orbgpu clamps (tested below against itself).
int random_threshold(Rng& rng) {
  constexpr int kSpecial[] = {0, 1, 2, 7, 12, 20, 128, 253, 254, 255};
  if (uniform_int(rng, 0, 2) == 0) return kSpecial[uniform_int(rng, 0, 9)];
  return uniform_int(rng, 0, 60);
}

TEST(Fast, RandomWindowsWithTies) {
  Rng rng(31);
  int cases = 0, keypoints = 0;
  for (int i = 0; i < 4000; ++i) {
    const int w = uniform_int(rng, 1, 80), h = uniform_int(rng, 1, 80);
    const cv::Mat window = random_image(rng, w, h);
    for (int k = 0; k < 3; ++k) {
      const int t = random_threshold(rng);
      ASSERT_EQ(fast_difference(window, t), "") << w << "x" << h << " threshold " << t << " case " << i;
      std::vector<arith::Candidate> found;
      portable::fast_window(window, t, found);
      keypoints += static_cast<int>(found.size());
      ++cases;
    }
  }
  EXPECT_EQ(cases, 12000);
  EXPECT_GT(keypoints, 50000);  // the comparison is not vacuous
}

TEST(Fast, EveryThresholdOnTiedImages) {
  Rng rng(32);
  for (int i = 0; i < 24; ++i) {
    const Texture texture = i % 2 ? Texture::FewLevels : Texture::Binary;
    const cv::Mat window = random_image(rng, uniform_int(rng, 7, 48), uniform_int(rng, 7, 48), texture);
    for (int t = 0; t <= 255; ++t) ASSERT_EQ(fast_difference(window, t), "") << "threshold " << t;
  }
}

TEST(Fast, WindowsInsideALargerImage) {
  // Non-contiguous views, as ORB-SLAM3's cell windows are.
  Rng rng(33);
  for (int i = 0; i < 1500; ++i) {
    const cv::Mat parent = random_image(rng, uniform_int(rng, 8, 160), uniform_int(rng, 8, 160));
    const int w = uniform_int(rng, 1, parent.cols), h = uniform_int(rng, 1, parent.rows);
    const cv::Mat window =
        parent(cv::Rect(uniform_int(rng, 0, parent.cols - w), uniform_int(rng, 0, parent.rows - h), w, h));
    const int t = random_threshold(rng);
    ASSERT_EQ(fast_difference(window, t), "") << w << "x" << h << " threshold " << t;
  }
}

TEST(Fast, RealImageCrops) {
  Rng rng(34);
  int images = 0;
  for (const std::string& name : real_image_names()) {
    const cv::Mat img = load_image(name);
    if (img.empty()) continue;
    ++images;
    for (int i = 0; i < 60; ++i) {
      const int w = uniform_int(rng, 1, std::min(img.cols, 90)), h = uniform_int(rng, 1, std::min(img.rows, 90));
      const cv::Mat crop =
          img(cv::Rect(uniform_int(rng, 0, img.cols - w), uniform_int(rng, 0, img.rows - h), w, h));
      for (const int t : {20, 7, uniform_int(rng, 0, 40)})
        ASSERT_EQ(fast_difference(crop, t), "") << name << " " << w << "x" << h << " threshold " << t;
    }
    ASSERT_EQ(fast_difference(img, 20), "") << name << " whole";
  }
  EXPECT_GE(images, 8);
}

// ---- the per-pixel score ---------------------------------------------------------------------

// The segment test of FAST-9/16 as its definition states it.
bool is_corner_brute_force(const std::uint8_t* p, int pitch, int t) {
  const int centre = p[0];
  int ring[16];
  for (int k = 0; k < 16; ++k) ring[k] = p[arith::fast_ring_dy(k) * pitch + arith::fast_ring_dx(k)];
  for (int start = 0; start < 16; ++start) {
    bool brighter = true, darker = true;
    for (int j = 0; j < 9; ++j) {
      const int q = ring[(start + j) % 16];
      brighter = brighter && q > centre + t;
      darker = darker && q < centre - t;
    }
    if (brighter || darker) return true;
  }
  return false;
}

// A 7x7 patch whose ring is drawn to make arcs of every length around a random centre.
cv::Mat corner_patch(Rng& rng) {
  cv::Mat patch = random_image(rng, 7, 7, static_cast<Texture>(uniform_int(rng, 0, 3)));
  const int centre = uniform_int(rng, 0, 255);
  patch.at<std::uint8_t>(3, 3) = static_cast<std::uint8_t>(centre);
  const int arc_start = uniform_int(rng, 0, 15), arc_length = uniform_int(rng, 6, 16);
  const int sign = uniform_int(rng, 0, 1) ? 1 : -1;
  const int spread = uniform_int(rng, 0, 3) == 0 ? 0 : uniform_int(rng, 1, 80);
  for (int j = 0; j < arc_length; ++j) {
    const int k = (arc_start + j) % 16;
    const int delta = uniform_int(rng, 1, 255) - (spread ? uniform_int(rng, 0, spread) : 0);
    patch.at<std::uint8_t>(3 + arith::fast_ring_dy(k), 3 + arith::fast_ring_dx(k)) =
        cv::saturate_cast<std::uint8_t>(centre + sign * delta);
  }
  return patch;
}

TEST(FastScore, CornerExactlyWhenScoreReachesThreshold) {
  Rng rng(35);
  int corners = 0;
  for (int i = 0; i < 3000; ++i) {
    const cv::Mat patch = corner_patch(rng);
    const std::uint8_t* centre = patch.ptr<std::uint8_t>(3) + 3;
    const int pitch = static_cast<int>(patch.step);
    const int score = arith::fast_score(centre, pitch);
    ASSERT_LE(score, 254);
    for (int t = 0; t <= 255; ++t)
      ASSERT_EQ(is_corner_brute_force(centre, pitch, t), score >= t) << "threshold " << t << " score " << score;
    corners += score >= 0;
  }
  for (int i = 0; i < 200000; ++i) {
    const cv::Mat patch = corner_patch(rng);
    const std::uint8_t* centre = patch.ptr<std::uint8_t>(3) + 3;
    const int pitch = static_cast<int>(patch.step);
    const int score = arith::fast_score(centre, pitch);
    ASSERT_LE(score, 254);
    if (score >= 0) {
      ++corners;
      ASSERT_TRUE(is_corner_brute_force(centre, pitch, score)) << "score " << score;
    } else {
      ASSERT_FALSE(is_corner_brute_force(centre, pitch, 0));
    }
    ASSERT_FALSE(is_corner_brute_force(centre, pitch, score + 1)) << "score " << score;
  }
  EXPECT_GT(corners, 50000);
}

std::vector<std::tuple<float, float, float>> portable_fast(const cv::Mat& window, int threshold) {
  std::vector<arith::Candidate> found;
  portable::fast_window(window, threshold, found);
  std::vector<std::tuple<float, float, float>> out;
  for (const arith::Candidate& c : found) out.emplace_back(c.x, c.y, c.response);
  return out;
}

TEST(Fast, OutOfRangeThresholdsAreClamped) {
  Rng rng(36);
  for (int i = 0; i < 300; ++i) {
    const cv::Mat window = random_image(rng, uniform_int(rng, 1, 60), uniform_int(rng, 1, 60));
    const auto at_zero = portable_fast(window, 0);
    for (const int t : {-1, -50, -255, -256, -1000}) ASSERT_EQ(portable_fast(window, t), at_zero);
    for (const int t : {256, 511, 1000}) ASSERT_TRUE(portable_fast(window, t).empty());
    ASSERT_TRUE(portable_fast(window, 255).empty());  // scores never exceed 254
  }
}

TEST(FastScore, PreTestNeverRejectsACorner) {
  Rng rng(31);
  long corners = 0, rejected = 0;
  for (int i = 0; i < 300; ++i) {
    const cv::Mat img = random_image(rng, 40, 40);
    for (int t : {0, 1, 7, 20, 60, 200}) {
      for (int y = 3; y < img.rows - 3; ++y)
        for (int x = 3; x < img.cols - 3; ++x) {
          const std::uint8_t* p = img.ptr(y) + x;
          const bool corner = arith::fast_score(p, static_cast<int>(img.step)) >= t;
          const bool maybe = arith::fast_may_be_corner(p, static_cast<int>(img.step), t);
          ASSERT_TRUE(maybe || !corner) << "rejected a corner at (" << x << "," << y << ") t=" << t;
          corners += corner;
          rejected += !maybe;
        }
    }
  }
  EXPECT_GT(corners, 10000);   // the check saw real corners
  EXPECT_GT(rejected, 100000);  // and the pre-test rejects most other pixels
}

TEST(FastScore, ThresholdClamp) {
  EXPECT_EQ(arith::fast_clamp_threshold(-5), 0);
  EXPECT_EQ(arith::fast_clamp_threshold(0), 0);
  EXPECT_EQ(arith::fast_clamp_threshold(255), 255);
  EXPECT_EQ(arith::fast_clamp_threshold(300), 255);
}

}  // namespace
}  // namespace orbgpu::test
