// Every golden of the real ORB-SLAM3 stereo matcher, byte for byte, on both host backends: the
// whole stereo front end (extraction + matching), and the matcher alone on the golden's own
// extractor dumps.
#include <gtest/gtest.h>

#include <tuple>

#include "orbgpu/dump.hpp"
#include "orbgpu/extractor.hpp"
#include "orbgpu/stereo_dump.hpp"
#include "support/golden.hpp"
#include "support/imgcodecs_decoder.hpp"
#include "support/stereo_golden.hpp"

namespace orbgpu::test {
namespace {

struct Pair {
  cv::Mat left, right;
};

Pair load_pair(const StereoGolden& g) {
  Pair p{load_stereo_image(g, false), load_stereo_image(g, true)};
  return p;
}

class StereoGoldenTest : public ::testing::TestWithParam<std::tuple<size_t, Backend>> {};

TEST_P(StereoGoldenTest, FrontEndIsByteIdentical) {
  const StereoGolden& g = stereo_goldens()[std::get<0>(GetParam())];
  const Pair p = load_pair(g);
  ASSERT_FALSE(p.left.empty() || p.right.empty()) << "images of " << g.name << " not found";
  Extractor ex(g.config, std::get<1>(GetParam()));
  const StereoFeatures s = ex.extract_stereo(p.left, p.right, g.calibration());
  EXPECT_EQ(first_difference(read_file(stereo_golden_path(g.dumps + ".L.tsv")),
                             format_dump(s.left, p.left.size())), "");
  EXPECT_EQ(first_difference(read_file(stereo_golden_path(g.dumps + ".R.tsv")),
                             format_dump(s.right, p.right.size())), "");
  EXPECT_EQ(first_difference(read_file(stereo_golden_path(g.name + ".tsv")),
                             format_stereo_dump(s, p.left.size(), g.calibration())), "");
}

TEST_P(StereoGoldenTest, MatcherAloneOnTheGoldenDumps) {
  const StereoGolden& g = stereo_goldens()[std::get<0>(GetParam())];
  const Pair p = load_pair(g);
  ASSERT_FALSE(p.left.empty() || p.right.empty()) << "images of " << g.name << " not found";
  // The pyramids come from extracting the images; the keypoints and descriptors from the dumps.
  Extractor ex(g.config, std::get<1>(GetParam()));
  ex.extract_stereo(p.left, p.right, LappingArea{0, 0}, LappingArea{0, 0});
  StereoFeatures s;
  s.left = read_dump(stereo_golden_path(g.dumps + ".L.tsv")).features;
  s.right = read_dump(stereo_golden_path(g.dumps + ".R.tsv")).features;
  const StereoMatcher matcher = std::get<1>(GetParam()) == Backend::Reference
                                    ? StereoMatcher::Reference
                                    : StereoMatcher::Portable;
  // extract_stereo with lappings extracts the right image first; stereo_pyramid keeps both.
  s.matches = match_stereo(s.left, s.right, ex.stereo_pyramid(0), ex.stereo_pyramid(1),
                           ex.scales(), g.calibration(), matcher);
  EXPECT_EQ(first_difference(read_file(stereo_golden_path(g.name + ".tsv")),
                             format_stereo_dump(s, p.left.size(), g.calibration())), "");
}

std::string name_of(const ::testing::TestParamInfo<std::tuple<size_t, Backend>>& info) {
  return stereo_goldens()[std::get<0>(info.param)].name + "_" + to_string(std::get<1>(info.param));
}

INSTANTIATE_TEST_SUITE_P(AllGoldens, StereoGoldenTest,
                         ::testing::Combine(::testing::Range<size_t>(0, 12),
                                            ::testing::Values(Backend::Reference, Backend::Portable)),
                         name_of);

TEST(StereoGoldens, TableCoversEveryGoldenFile) {
  EXPECT_EQ(stereo_goldens().size(), 12u);
  for (const StereoGolden& g : stereo_goldens())
    EXPECT_NO_THROW(read_stereo_dump(stereo_golden_path(g.name + ".tsv"))) << g.name;
}

}  // namespace
}  // namespace orbgpu::test
