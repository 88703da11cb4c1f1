// Regression tests of what fuzzing and the sanitizer builds found (tests/fuzz/README.md lists
// each finding, its input under corpus/<harness>/finding_* and the fix).
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "orbgpu/dump.hpp"
#include "orbgpu/eval/trajectory_file.hpp"
#include "orbgpu/extractor.hpp"
#include "orbgpu/extractor_config.hpp"
#include "orbgpu/scale_tables.hpp"
#include "fuzz_support.hpp"
#include "orbgpu/io/euroc.hpp"

namespace orbgpu::fuzz {
namespace {

template <typename Exception, typename F>
std::string message_of(F&& f) {
  try {
    f();
  } catch (const Exception& e) {
    return e.what();
  }
  return "<nothing thrown>";
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// golden_dump finding_header_count_allocates: parse_dump reserved storage for the header's
// keypoint count before reading a line, so "# n=2000000000 ..." asked for 64 GB; a count beyond
// int was read by sscanf's %d (undefined behaviour).
TEST(DumpFindings, HeaderCountAllocatesNothingBeforeItsLinesExist) {
  std::istringstream in("# n=2000000000 monoIndex=3 w=100 h=130\n");
  const std::string message = message_of<std::runtime_error>([&] { parse_dump(in, "big.tsv"); });
  EXPECT_TRUE(contains(message, "big.tsv:2: file ends after 0 of 2000000000 keypoints")) << message;
}

TEST(DumpFindings, HeaderNumbersBeyondIntAreRejected) {
  for (const char* header : {"# n=22222222222222222220 monoIndex=3 w=100 h=130",
                             "# n=5 monoIndex=99999999999 w=100 h=130",
                             "# n=5 monoIndex=3 w=100 h=-99999999999", "# n=5 monoIndex=3 w=100"}) {
    std::istringstream in(std::string(header) + "\n");
    const std::string message = message_of<std::runtime_error>([&] { parse_dump(in, "h.tsv"); });
    EXPECT_TRUE(contains(message, "h.tsv:1: bad header")) << header << ": " << message;
  }
}

TEST(DumpFindings, WellFormedHeadersStillParse) {
  std::istringstream in("# n=0 monoIndex=0 w=640 h=480\n");
  const Dump dump = parse_dump(in, "empty.tsv");
  EXPECT_TRUE(dump.features.keypoints.empty());
  EXPECT_TRUE(dump.features.descriptors.empty());
  EXPECT_EQ(dump.image_size, cv::Size(640, 480));
}

// extractor_agreement finding_patch_size_overflow: scale_factor 16 with 12 levels passed
// validate(), and ScaleTables computed the patch size int(31 * 16^11), a float-to-int overflow
// (undefined behaviour; ORB-SLAM3 has the same expression). validate() now bounds the top
// level's scale by the largest image side.
TEST(ConfigFindings, TopLevelScaleIsBoundedByTheLargestImageSide) {
  ExtractorConfig config;
  config.scale_factor = 16.f;
  config.nlevels = 12;
  const std::string message = message_of<std::invalid_argument>([&] { config.validate(); });
  EXPECT_TRUE(contains(message, "scale_factor^(nlevels - 1) must be at most 32768")) << message;
  EXPECT_THROW(Extractor(config, Backend::Reference), std::invalid_argument);
  EXPECT_THROW(ScaleTables::compute(config), std::invalid_argument);

  config.scale_factor = 2.f;
  config.nlevels = 17;  // 2^16
  EXPECT_THROW(config.validate(), std::invalid_argument);
  config.nlevels = 16;  // 2^15 = 32768: the largest accepted
  EXPECT_NO_THROW(config.validate());
  const ScaleTables tables = ScaleTables::compute(config);
  EXPECT_EQ(tables.scale_factors.back(), 32768.f);
  EXPECT_EQ(tables.patch_sizes.back(), 31 * 32768);
}

// The settings loader converted any number to int; 1e20 or .nan is undefined behaviour there.
TEST(ConfigFindings, SettingsNumbersBeyondIntAreRejected) {
  for (const char* value : {"1e20", "-1e20", ".nan", ".inf", "3e9"}) {
    const std::filesystem::path file = ScratchDir::write(
        "settings.yaml", std::string("%YAML:1.0\nORBextractor.nFeatures: ") + value + "\n");
    const std::string message =
        message_of<std::invalid_argument>([&] { load_orbslam3_settings(file.string()); });
    EXPECT_TRUE(contains(message, "ORBextractor.nFeatures is out of range")) << value << ": "
                                                                             << message;
  }
  const std::filesystem::path file =
      ScratchDir::write("settings.yaml", "%YAML:1.0\nORBextractor.nFeatures: 2000.9\n");
  EXPECT_EQ(load_orbslam3_settings(file.string()).nfeatures, 2000);  // truncated, as before
}

// orbslam3_settings finding_features_per_level_exceed (a wrong harness invariant, not a library
// bug): with scaleFactor 6 the rounded shares of the levels before the last can add up to more
// than nfeatures (here 1201 of 1200), and ORB-SLAM3 gives the last level max(1200 - 1201, 0) = 0.
// orbgpu keeps that split bit for bit. (The input itself, 8 levels of factor 6, is now refused by
// validate(): 6^7 is beyond kMaxLevelScale.)
TEST(ConfigFindings, FeaturesPerLevelMayExceedNfeaturesAsInOrbSlam3) {
  ExtractorConfig config;
  config.scale_factor = 6.f;
  config.nlevels = 6;
  const ScaleTables tables = ScaleTables::compute(config);
  EXPECT_EQ(tables.features_per_level, (std::vector<int>{1000, 167, 28, 5, 1, 0}));
}

// orbslam3_settings finding_top_level_sequence: a settings file whose top level is a YAML
// sequence made cv::FileStorage's lookup throw cv::Exception (an assertion) out of
// load_orbslam3_settings, which documents std::runtime_error for unreadable files.
TEST(ConfigFindings, SettingsWhoseTopLevelIsNotAMapAreARuntimeError) {
  for (const char* text : {"%YAML:1.0\n- 1\n- 2\n", "%YAML:1.0\n-\n"}) {
    const std::filesystem::path file = ScratchDir::write("sequence.yaml", text);
    const std::string message =
        message_of<std::runtime_error>([&] { load_orbslam3_settings(file.string()); });
    EXPECT_TRUE(contains(message, "its top level is not a map of settings")) << text << message;
  }
}

// sensor_yaml finding_resolution_beyond_int: read_camera_yaml converted the resolution to int
// before checking it; 7.8e69 is undefined behaviour there.
TEST(SensorFindings, ResolutionBeyondIntIsADatasetError) {
  const std::string intrinsics = "intrinsics: [458.654, 457.296, 367.215, 248.375]\n";
  for (const char* resolution : {"[7.8e69, 480]", "[752, -1e30]", "[752, nan]", "[0.5, 480]"}) {
    const std::filesystem::path file = ScratchDir::write(
        "sensor.yaml", std::string("resolution: ") + resolution + "\n" + intrinsics);
    const std::string message = message_of<io::DatasetError>([&] { io::read_camera_yaml(file); });
    EXPECT_TRUE(contains(message, "resolution must be positive and below 2^31"))
        << resolution << ": " << message;
  }
  const std::filesystem::path file =
      ScratchDir::write("sensor.yaml", "resolution: [752, 480]\n" + intrinsics);
  EXPECT_EQ(io::read_camera_yaml(file).width, 752);
}

// trajectory_file finding_nanoseconds_equal_in_seconds (found reviewing what the harness
// requires): two nanosecond stamps one double apart, strictly increasing as read, divide to the
// same number of seconds, and Trajectory::timestamps promises strictly increasing seconds.
TEST(TrajectoryFindings, NanosecondStampsThatCollapseInSecondsAreRejected) {
  const std::filesystem::path file = ScratchDir::write(
      "collapse.csv", "1122363259158050944,0,0,0,1,0,0,0\n1122363259158051072,0,0,0,1,0,0,0\n");
  try {
    eval::read_trajectory_file(file, eval::TrajectoryFormat::euroc_csv);
    FAIL() << "no DatasetError";
  } catch (const io::DatasetError& e) {
    EXPECT_EQ(e.line(), 2u);
    EXPECT_TRUE(contains(e.what(), "too close to tell apart in seconds")) << e.what();
  }
  const std::filesystem::path apart = ScratchDir::write(
      "apart.csv", "1122363259158050944,0,0,0,1,0,0,0\n1122363259158051328,0,0,0,1,0,0,0\n");
  const eval::TrajectoryFile ok = eval::read_trajectory_file(apart, eval::TrajectoryFormat::euroc_csv);
  ASSERT_EQ(ok.trajectory.timestamps.size(), 2u);
  EXPECT_LT(ok.trajectory.timestamps[0], ok.trajectory.timestamps[1]);
}

// image_loader finding_dicom_signature_aborts: a file named .png whose byte 128 starts "DICM" went
// to cv::imread, which chose Debian's DICOM decoder (GDCM); on this malformed file GDCM failed an
// assert() and aborted the process. Only files with the signature of a format OpenCV tries before
// DICOM reach imread now.
TEST(ImageFindings, ADicomPreambleIsRefusedBeforeAnyDecoderSeesIt) {
  std::string bytes(128, '\xff');
  bytes += "DICM\n5";
  for (const char* name : {"frame.png", "frame", "frame.jpg"}) {
    const std::filesystem::path file = ScratchDir::write(name, bytes);
    const std::string message = message_of<io::DatasetError>([&] { io::load_gray_image(file); });
    EXPECT_TRUE(contains(message, file.string())) << name << ": " << message;
  }
}

TEST(ImageFindings, ASignatureAloneDoesNotMakeAnImage) {
  for (const char* head : {"\x89PNG\r\n\x1a\n", "\xff\xd8\xff", "BM", "II\x2a", "P5 "}) {
    std::string bytes(head);
    if (bytes == "II*") bytes.push_back('\0');
    bytes += std::string(200, 'j');
    const std::filesystem::path file = ScratchDir::write("frame.png", bytes);
    EXPECT_THROW(io::load_gray_image(file), io::DatasetError) << head;
  }
}

}  // namespace
}  // namespace orbgpu::fuzz
