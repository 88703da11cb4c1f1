// The synthetic test vectors of docs/algorithm.md 7 (hashes produced by the ORB-SLAM3 build).
#include <cstring>

#include <gtest/gtest.h>

#include "orbgpu/extractor.hpp"

namespace orbgpu {
namespace {

cv::Mat block_image(int bs) {
  cv::Mat img(480, 752, CV_8UC1);
  for (int y = 0; y < img.rows; ++y)
    for (int x = 0; x < img.cols; ++x) {
      const std::uint32_t a = static_cast<std::uint32_t>(x / bs), b = static_cast<std::uint32_t>(y / bs);
      std::uint32_t h = (a * 2654435761u) ^ (b * 2246822519u);
      h ^= h >> 15;
      h *= 2246822519u;
      h ^= h >> 13;
      img.at<std::uint8_t>(y, x) = static_cast<std::uint8_t>(h >> 24);
    }
  return img;
}

struct Fnv {
  std::uint64_t h = 0xcbf29ce484222325ull;
  void bytes(const void* p, size_t n) {
    const auto* c = static_cast<const std::uint8_t*>(p);
    for (size_t i = 0; i < n; ++i) h = (h ^ c[i]) * 0x100000001b3ull;
  }
  void f32(float v) { bytes(&v, 4); }
};

std::uint64_t output_hash(const Features& f) {
  Fnv fnv;
  for (size_t i = 0; i < f.keypoints.size(); ++i) {
    const cv::KeyPoint& k = f.keypoints[i];
    fnv.f32(k.pt.x);
    fnv.f32(k.pt.y);
    fnv.f32(k.size);
    fnv.f32(k.angle);
    fnv.f32(k.response);
    const std::int32_t o = k.octave;
    fnv.bytes(&o, 4);
    fnv.bytes(f.descriptors.ptr(static_cast<int>(i)), 32);
  }
  return fnv.h;
}

struct Vector {
  int bs, nfeatures;
  float scale;
  int nlevels, ini, min;
  LappingArea lap;
  int n, mono;
  std::uint64_t hash;
};

class SpecVectors : public ::testing::TestWithParam<Backend> {};

TEST_P(SpecVectors, OutputHashes) {
  const Vector vectors[] = {
      {8, 1200, 1.2f, 8, 20, 7, {0, 0}, 1004, 1004, 0x68dc947b3f433c74ull},
      {3, 1200, 1.2f, 8, 20, 7, {0, 0}, 1213, 1213, 0x6814d94d91f458b7ull},
      {3, 1000, 1.2f, 8, 20, 7, {0, 1000}, 1012, 0, 0x48f03b2b17973234ull},
      {8, 1200, 1.3f, 6, 25, 5, {0, 0}, 908, 908, 0x4e7e0ae2c3664c90ull},
  };
  for (const Vector& v : vectors) {
    Extractor ex(ExtractorConfig{v.nfeatures, v.scale, v.nlevels, v.ini, v.min}, GetParam());
    const Features f = ex.extract(block_image(v.bs), v.lap);
    EXPECT_EQ(static_cast<int>(f.keypoints.size()), v.n) << "bs=" << v.bs;
    EXPECT_EQ(f.mono_count, v.mono) << "bs=" << v.bs;
    EXPECT_EQ(output_hash(f), v.hash) << "bs=" << v.bs << " nfeatures=" << v.nfeatures;
  }
}

TEST_P(SpecVectors, PyramidHashes) {
  const std::uint64_t expected[8] = {0x05c289500b0bbb9dull, 0x86fbe395826f3940ull,
                                     0xeb6bfd14c084731eull, 0x8f83f055f801ecd4ull,
                                     0x8dc41d43b3baaf09ull, 0xbdcde31a1a7df74eull,
                                     0xb4469b3418b3e536ull, 0x03513181b3187a64ull};
  Extractor ex(ExtractorConfig{}, GetParam());
  ex.extract(block_image(3), LappingArea{0, 0});
  const std::vector<cv::Mat> pyr = ex.pyramid();
  ASSERT_EQ(pyr.size(), 8u);
  for (int l = 0; l < 8; ++l) {
    Fnv fnv;
    for (int y = 0; y < pyr[l].rows; ++y) fnv.bytes(pyr[l].ptr(y), pyr[l].cols);
    EXPECT_EQ(fnv.h, expected[l]) << "level " << l;
  }
}

INSTANTIATE_TEST_SUITE_P(CpuBackends, SpecVectors,
                         ::testing::Values(Backend::Reference, Backend::Portable),
                         [](const auto& info) { return to_string(info.param); });

}  // namespace
}  // namespace orbgpu
