// Monocular frames ({0, 1000}) against the "default" golden set, and the "kitti" and "variant"
// parameter sets on a few images, through the adapter.
#include <gtest/gtest.h>

#include "adapter_support.hpp"
#include "frame_like.h"
#include "support/golden.hpp"
#include "support/test_images.hpp"

namespace orbgpu::test {
namespace {

using ORB_SLAM3::ORBextractorBackend;
using orbgpu_adapter_test::FrameLike;

struct MonoCase {
  ORBextractorBackend backend;
  std::string folder, name;
};

void PrintTo(const MonoCase& c, std::ostream* os) {
  *os << backend_name(c.backend) << " " << c.folder << "/" << c.name;
}

std::vector<MonoCase> mono_cases() {
  const std::vector<std::string> few = {"aloeL", "left01", "graf1", "box_in_scene"};
  std::vector<MonoCase> cases;
  for (const ORBextractorBackend b : {ORBextractorBackend::Reference, ORBextractorBackend::Cuda}) {
    for (const std::string& n : golden_names("default")) cases.push_back({b, "default", n});
    for (const std::string folder : {"kitti", "variant"})
      for (const std::string& n : few) cases.push_back({b, folder, n});
  }
  return cases;
}

class AdapterMonoGolden : public ::testing::TestWithParam<MonoCase> {};

TEST_P(AdapterMonoGolden, ByteIdentical) {
  const MonoCase& c = GetParam();
  if (cuda_missing(c.backend)) GTEST_SKIP() << kNoCuda;
  const cv::Mat img = load_image(c.name);
  ASSERT_FALSE(img.empty()) << "sample image " << c.name << " not found in " << image_dir();

  const GoldenSet& set = golden_set(c.folder);
  ORB_SLAM3::ORBextractor extractor = make_adapter(set.config, c.backend);
  // The monocular constructor always passes {0, 1000}; other areas come from fisheye stereo.
  const bool mono_area = set.lapping.begin == 0 && set.lapping.end == 1000;
  const FrameLike frame = mono_area
                              ? FrameLike(img, &extractor)
                              : FrameLike(img, &extractor, set.lapping.begin, set.lapping.end);
  EXPECT_EQ(first_difference(read_file(golden_path(c.folder, c.name)),
                             adapter_dump(frame.mvKeys, frame.mDescriptors, frame.monoLeft,
                                          img.size())),
            "");
}

INSTANTIATE_TEST_SUITE_P(All, AdapterMonoGolden, ::testing::ValuesIn(mono_cases()),
                         [](const ::testing::TestParamInfo<MonoCase>& info) {
                           return test_name(backend_name(info.param.backend) + "_" +
                                            info.param.folder + "_" + info.param.name);
                         });

}  // namespace
}  // namespace orbgpu::test
