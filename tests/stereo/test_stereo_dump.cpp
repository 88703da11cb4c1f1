// The stereo dump format: round trip and malformed files.
#include <gtest/gtest.h>

#include <sstream>

#include "orbgpu/stereo_dump.hpp"

namespace orbgpu::test {
namespace {

StereoFeatures sample() {
  StereoFeatures s;
  s.left.keypoints.resize(3);
  s.right.keypoints.resize(5);
  s.matches.u_right = {-1.0f, 123.456787f, 99.99f};
  s.matches.depth = {-1.0f, 0.333333343f, 4787.2002f};
  return s;
}

TEST(StereoDump, RoundTripsExactly) {
  const StereoCalibration c{435.2f, 47.872f};
  const std::string text = format_stereo_dump(sample(), cv::Size(752, 480), c);
  EXPECT_EQ(text.substr(0, text.find('\n')),
            "# nLeft=3 nRight=5 matched=2 w=752 h=480 fx=435.200012 bf=47.8720016");
  std::istringstream in(text);
  const StereoDump d = parse_stereo_dump(in, "sample");
  EXPECT_EQ(d.left_count, 3);
  EXPECT_EQ(d.right_count, 5);
  EXPECT_EQ(d.matched, 2);
  EXPECT_EQ(d.image_size, cv::Size(752, 480));
  EXPECT_EQ(d.calibration.fx, c.fx);
  EXPECT_EQ(d.calibration.bf, c.bf);
  EXPECT_EQ(d.matches.u_right, sample().matches.u_right);
  EXPECT_EQ(d.matches.depth, sample().matches.depth);
}

TEST(StereoDump, MalformedFilesNameFileAndLine) {
  const char* bad[] = {
      "",
      "nLeft=1\n",
      "# nLeft=1 nRight=0 matched=0 w=10 h=10 fx=1\n0\t-1\t-1\n",
      "# nLeft=2 nRight=0 matched=0 w=10 h=10 fx=1 bf=1\n0\t-1\t-1\n",
      "# nLeft=1 nRight=0 matched=1 w=10 h=10 fx=1 bf=1\n0\t-1\t-1\n",
      "# nLeft=1 nRight=0 matched=0 w=10 h=10 fx=1 bf=1\n1\t-1\t-1\n",
      "# nLeft=1 nRight=0 matched=0 w=10 h=10 fx=1 bf=1\n0\tx\t-1\n",
      "# nLeft=1 nRight=0 matched=0 w=10 h=10 fx=1 bf=1\n0\t-1\t-1\t7\n",
  };
  for (const char* text : bad) {
    std::istringstream in(text);
    try {
      parse_stereo_dump(in, "broken.tsv");
      ADD_FAILURE() << "accepted: " << text;
    } catch (const std::runtime_error& e) {
      EXPECT_EQ(std::string(e.what()).rfind("broken.tsv:", 0), 0u) << e.what();
    }
  }
  EXPECT_THROW(read_stereo_dump("/nonexistent/file.tsv"), std::runtime_error);
}

}  // namespace
}  // namespace orbgpu::test
