// Stereo frames as ORB-SLAM3 builds them: two extractors on two threads, lapping area {0, 0},
// each output byte-identical to the "stereo" golden dump of its image.
#include <algorithm>

#include <gtest/gtest.h>

#include "adapter_support.hpp"
#include "frame_like.h"
#include "support/golden.hpp"
#include "support/test_images.hpp"

namespace orbgpu::test {
namespace {

using ORB_SLAM3::ORBextractorBackend;
using orbgpu_adapter_test::FrameLike;

struct StereoCase {
  ORBextractorBackend backend;
  std::string left, right;
};

void PrintTo(const StereoCase& c, std::ostream* os) {
  *os << backend_name(c.backend) << " " << c.left << "/" << c.right;
}

// The golden images that form stereo pairs: aloeL/aloeR, left/right, leftNN/rightNN.
std::vector<StereoCase> stereo_cases() {
  const std::vector<std::string> names = golden_names("stereo");
  const auto has = [&](const std::string& n) {
    return std::find(names.begin(), names.end(), n) != names.end();
  };
  std::vector<StereoCase> cases;
  for (const ORBextractorBackend b : {ORBextractorBackend::Reference, ORBextractorBackend::Cuda})
    for (const std::string& n : names) {
      std::string right;
      if (n.rfind("left", 0) == 0) right = "right" + n.substr(4);
      else if (n.size() > 1 && n.back() == 'L') right = n.substr(0, n.size() - 1) + "R";
      if (!right.empty() && has(right)) cases.push_back({b, n, right});
    }
  return cases;
}

class AdapterStereoGolden : public ::testing::TestWithParam<StereoCase> {};

TEST_P(AdapterStereoGolden, BothImagesByteIdentical) {
  const StereoCase& c = GetParam();
  if (cuda_missing(c.backend)) GTEST_SKIP() << kNoCuda;
  const cv::Mat left = load_image(c.left), right = load_image(c.right);
  ASSERT_FALSE(left.empty() || right.empty()) << "sample images not found in " << image_dir();

  const ExtractorConfig& config = golden_set("stereo").config;
  ORB_SLAM3::ORBextractor extractor_left = make_adapter(config, c.backend);
  ORB_SLAM3::ORBextractor extractor_right = make_adapter(config, c.backend);
  const FrameLike frame(left, right, &extractor_left, &extractor_right);

  EXPECT_EQ(first_difference(read_file(golden_path("stereo", c.left)),
                             adapter_dump(frame.mvKeys, frame.mDescriptors, frame.monoLeft,
                                          left.size())),
            "");
  EXPECT_EQ(first_difference(read_file(golden_path("stereo", c.right)),
                             adapter_dump(frame.mvKeysRight, frame.mDescriptorsRight,
                                          frame.monoRight, right.size())),
            "");
  // Each extractor keeps the pyramid of its own image.
  EXPECT_EQ(cv::norm(extractor_left.mvImagePyramid[0], left, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(extractor_right.mvImagePyramid[0], right, cv::NORM_INF), 0.0);
}

TEST(AdapterStereoGoldenCases, PairsFound) {
  // aloe, left/right and left01..left14 but left10 (not in opencv-doc), on two backends.
  EXPECT_EQ(stereo_cases().size(), 2 * 15u);
}

INSTANTIATE_TEST_SUITE_P(Pairs, AdapterStereoGolden, ::testing::ValuesIn(stereo_cases()),
                         [](const ::testing::TestParamInfo<StereoCase>& info) {
                           return test_name(backend_name(info.param.backend) + "_" +
                                            info.param.left + "_" + info.param.right);
                         });

}  // namespace
}  // namespace orbgpu::test
