// Scale tables and budgets against the values docs/algorithm.md lists (3.1, 3.2.1).
#include <cstring>

#include <gtest/gtest.h>

#include "orbgpu/scale_tables.hpp"

namespace orbgpu {
namespace {

std::uint32_t bits(float f) {
  std::uint32_t b;
  std::memcpy(&b, &f, 4);
  return b;
}

TEST(ScaleTables, ScaleFactorsMatchTheSpecBits) {
  const ScaleTables t = ScaleTables::compute(ExtractorConfig{});
  const std::uint32_t s[8] = {0x3f800000, 0x3f99999a, 0x3fb851ec, 0x3fdd2f1c,
                              0x4004b5de, 0x401f40a4, 0x403f1a5f, 0x406552d9};
  const std::uint32_t inv[8] = {0x3f800000, 0x3f555555, 0x3f31c71c, 0x3f1425ec,
                                0x3ef6e9de, 0x3ecdc2e4, 0x3eab77bd, 0x3e8ee3c8};
  const int patch[8] = {31, 37, 44, 53, 64, 77, 92, 111};
  for (int l = 0; l < 8; ++l) {
    EXPECT_EQ(bits(t.scale_factors[l]), s[l]) << l;
    EXPECT_EQ(bits(t.inv_scale_factors[l]), inv[l]) << l;
    EXPECT_EQ(t.patch_sizes[l], patch[l]) << l;
  }
}

TEST(ScaleTables, FeatureBudgetsMatchTheSpec) {
  const std::vector<std::pair<int, std::vector<int>>> cases = {
      {1000, {217, 181, 151, 126, 105, 87, 73, 60}},
      {1200, {261, 217, 181, 151, 126, 105, 87, 72}},
      {1500, {326, 271, 226, 189, 157, 131, 109, 91}},
      {2000, {434, 362, 302, 251, 209, 175, 145, 122}},
      {5000, {1086, 905, 754, 628, 524, 436, 364, 303}},
      {7500, {1629, 1357, 1131, 943, 785, 655, 545, 455}}};
  for (const auto& [n, expected] : cases) {
    ExtractorConfig c;
    c.nfeatures = n;
    EXPECT_EQ(ScaleTables::compute(c).features_per_level, expected) << n;
  }
}

TEST(ScaleTables, LevelSizesMatchTheSpec) {
  const ScaleTables t = ScaleTables::compute(ExtractorConfig{});
  const std::vector<std::pair<cv::Size, std::vector<cv::Size>>> cases = {
      {{752, 480}, {{752, 480}, {627, 400}, {522, 333}, {435, 278}, {363, 231}, {302, 193}, {252, 161}, {210, 134}}},
      {{1241, 376}, {{1241, 376}, {1034, 313}, {862, 261}, {718, 218}, {598, 181}, {499, 151}, {416, 126}, {346, 105}}},
      {{600, 350}, {{600, 350}, {500, 292}, {417, 243}, {347, 203}, {289, 169}, {241, 141}, {201, 117}, {167, 98}}}};
  for (const auto& [input, sizes] : cases)
    for (int l = 0; l < 8; ++l) EXPECT_EQ(t.level_size(input, l), sizes[l]) << input << " level " << l;
}

}  // namespace
}  // namespace orbgpu
