// orbgpu::io reads generated sequences and reports damaged ones precisely.
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "orbgpu/io/euroc.hpp"
#include "synth/sequence_simulator.hpp"
#include "test_support.hpp"

namespace orbgpu::io {
namespace {

namespace fs = std::filesystem;
using synth::testing::TempDir;

void append_line(const fs::path& file, const std::string& line) {
  std::ofstream out(file, std::ios::app);
  out << line << '\n';
}

void write_text(const fs::path& file, const std::string& text) {
  fs::create_directories(file.parent_path());
  std::ofstream out(file, std::ios::binary);
  out << text;
}

// Expects `action` to throw a DatasetError whose message names `file` (and `line`).
template <typename Action>
void expect_dataset_error(Action action, const fs::path& file, std::size_t line = 0) {
  try {
    action();
    ADD_FAILURE() << "no DatasetError thrown";
  } catch (const DatasetError& error) {
    EXPECT_EQ(error.file(), file);
    const std::string message = error.what();
    EXPECT_NE(message.find(file.string()), std::string::npos) << message;
    if (line > 0) {
      EXPECT_EQ(error.line(), line);
      EXPECT_NE(message.find(file.string() + ":" + std::to_string(line)), std::string::npos)
          << message;
    }
  }
}

class GeneratedSequence : public ::testing::Test {
 protected:
  void SetUp() override {
    synth::SynthConfig config = synth::testing::short_config(dir_.path(), 0.5);
    synth::write_sequence(config);
  }
  fs::path mav0() const { return dir_.path() / "mav0"; }

  TempDir dir_;
};

TEST_F(GeneratedSequence, ListsStereoFramesImuAndGroundTruth) {
  const EurocSequence sequence(dir_.path());
  EXPECT_EQ(sequence.mav0(), mav0());
  ASSERT_TRUE(sequence.has_stereo());
  ASSERT_EQ(sequence.frames(0).size(), 10u);  // 0.5 s at 20 Hz
  ASSERT_EQ(sequence.frames(1).size(), 10u);
  EXPECT_EQ(sequence.frames(0).front().timestamp_ns, synth::kDefaultStartNs);
  for (std::size_t i = 1; i < sequence.frames(0).size(); ++i) {
    EXPECT_EQ(sequence.frames(0)[i].timestamp_ns - sequence.frames(0)[i - 1].timestamp_ns,
              50000000);
  }
  const std::vector<StereoFrame> pairs = sequence.stereo_pairs();
  ASSERT_EQ(pairs.size(), 10u);
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    EXPECT_EQ(pairs[i].left_index, i);
    EXPECT_EQ(pairs[i].right_index, i);
    EXPECT_EQ(sequence.frames(1)[pairs[i].right_index].timestamp_ns, pairs[i].timestamp_ns);
  }
  sequence.check_image_files();
  for (int camera = 0; camera < 2; ++camera) {
    const cv::Mat image = sequence.load_image(camera, 3);
    EXPECT_EQ(image.cols, 752);
    EXPECT_EQ(image.rows, 480);
    EXPECT_EQ(image.type(), CV_8UC1);
  }

  ASSERT_TRUE(sequence.has_imu());
  ASSERT_TRUE(sequence.has_ground_truth());
  const std::vector<ImuSample> imu = sequence.imu();
  const std::vector<GroundTruthState> truth = sequence.ground_truth();
  EXPECT_EQ(imu.size(), 101u);
  EXPECT_EQ(truth.size(), imu.size());
  EXPECT_EQ(imu.front().timestamp_ns, synth::kDefaultStartNs);
  EXPECT_GE(imu.back().timestamp_ns, sequence.frames(0).back().timestamp_ns);
  const auto& q = truth.front().orientation;
  EXPECT_NEAR(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3], 1.0, 1e-12);
}

TEST_F(GeneratedSequence, ReadsTheSensorYamlFiles) {
  const EurocSequence sequence(dir_.path());
  const std::optional<CameraCalibration> cam0 = sequence.camera_calibration(0);
  ASSERT_TRUE(cam0.has_value());
  EXPECT_EQ(cam0->width, 752);
  EXPECT_EQ(cam0->height, 480);
  EXPECT_DOUBLE_EQ(cam0->fx, 458);
  EXPECT_DOUBLE_EQ(cam0->fy, 458);
  EXPECT_DOUBLE_EQ(cam0->cx, 367);
  EXPECT_DOUBLE_EQ(cam0->cy, 248);
  EXPECT_DOUBLE_EQ(cam0->rate_hz, 20);
  EXPECT_EQ(cam0->distortion, std::vector<double>(4, 0.0));
  const std::optional<CameraCalibration> cam1 = sequence.camera_calibration(1);
  ASSERT_TRUE(cam1.has_value());
  // Rectified rig: cam1 = cam0 moved 0.11 m along camera x, i.e. along body -y.
  EXPECT_DOUBLE_EQ(cam0->T_BS[7] - cam1->T_BS[7], 0.11);
  EXPECT_DOUBLE_EQ(cam0->T_BS[3], cam1->T_BS[3]);

  const ImuCalibration imu = read_imu_yaml(mav0() / "imu0" / "sensor.yaml");
  EXPECT_DOUBLE_EQ(imu.rate_hz, 200);
  EXPECT_DOUBLE_EQ(imu.gyroscope_noise_density, 1.6968e-04);
  EXPECT_DOUBLE_EQ(imu.accelerometer_random_walk, 3.0e-3);
  EXPECT_DOUBLE_EQ(imu.T_BS[0], 1.0);
}

TEST_F(GeneratedSequence, CorruptCameraCsvLineIsReportedWithItsLineNumber) {
  const fs::path csv = mav0() / "cam0" / "data.csv";
  append_line(csv, "14036365x9763555584,broken.png");  // line 12: header + 10 frames + 1
  expect_dataset_error([&] { EurocSequence sequence(dir_.path()); }, csv, 12);
}

TEST_F(GeneratedSequence, MissingFieldAndDecreasingTimestampsAreReported) {
  const fs::path imu_csv = mav0() / "imu0" / "data.csv";
  append_line(imu_csv, "1403636590000000000,0.1,0.2");
  const EurocSequence sequence(dir_.path());
  expect_dataset_error([&] { sequence.imu(); }, imu_csv, 103);

  const fs::path cam1_csv = mav0() / "cam1" / "data.csv";
  append_line(cam1_csv, "1403636579763555584,1403636579763555584.png");
  expect_dataset_error([&] { EurocSequence again(dir_.path()); }, cam1_csv, 12);
}

TEST_F(GeneratedSequence, MissingImageIsListedButLoadingItNamesTheFile) {
  const EurocSequence sequence(dir_.path());
  const fs::path missing = sequence.frames(1)[4].path;
  fs::remove(missing);
  const EurocSequence listed(dir_.path());  // listing does not touch the images
  EXPECT_EQ(listed.frames(1).size(), 10u);
  expect_dataset_error([&] { listed.load_image(1, 4); }, missing);
  expect_dataset_error([&] { listed.check_image_files(); }, mav0() / "cam1" / "data.csv", 6);
  EXPECT_NO_THROW(listed.load_image(1, 3));
}

TEST_F(GeneratedSequence, CorruptImageNamesTheFile) {
  const EurocSequence sequence(dir_.path());
  const fs::path image = sequence.frames(0)[2].path;
  write_text(image, "this is not a png");
  expect_dataset_error([&] { sequence.load_image(0, 2); }, image);
  EXPECT_THROW(sequence.load_image(0, 99), std::out_of_range);
}

// A PGM as the netpbm format allows it: comments and any whitespace between header fields.
TEST(PgmImage, ReadsHeaderCommentsAndEqualsTheWrittenPixels) {
  const TempDir dir;
  const fs::path file = dir.path() / "frame.PGM";
  cv::Mat expected(3, 5, CV_8UC1);
  for (int i = 0; i < 15; ++i) expected.data[i] = static_cast<uchar>(i * 17);
  write_text(file, "P5\n# written by a test\n5  3\n# max\n255\n" +
                       std::string(reinterpret_cast<const char*>(expected.data), 15));
  for (const cv::Mat& image : {read_pgm(file), load_gray_image(file)}) {
    ASSERT_EQ(image.type(), CV_8UC1);
    ASSERT_EQ(image.size(), expected.size());
    EXPECT_EQ(cv::countNonZero(image != expected), 0);
  }
}

TEST(PgmImage, DamagedFilesNameTheFile) {
  const TempDir dir;
  const fs::path file = dir.path() / "bad.pgm";
  for (const std::string text : {"P6\n2 2\n255\nabcdabcdabcd", "P5\n2 x\n255\nabcd", "P5\n2 2\n65535\nabcdabcd",
                                 "P5\n0 2\n255\n", "P5\n99999 2\n255\n", "P5\n2 2\n255\nabc", "P5"}) {
    write_text(file, text);
    expect_dataset_error([&] { read_pgm(file); }, file);
    expect_dataset_error([&] { load_gray_image(file); }, file);
  }
  expect_dataset_error([&] { read_pgm(dir.path() / "missing.pgm"); }, dir.path() / "missing.pgm");
}

TEST(EurocReader, MissingDirectoriesAreReported) {
  const TempDir dir;
  expect_dataset_error([&] { EurocSequence sequence(dir.path() / "nope"); }, dir.path() / "nope");
  expect_dataset_error([&] { EurocSequence sequence(dir.path()); }, dir.path());
  fs::create_directories(dir.path() / "mav0" / "cam0");
  expect_dataset_error([&] { EurocSequence sequence(dir.path()); },
                       dir.path() / "mav0" / "cam0" / "data.csv");
}

TEST(EurocReader, MonocularSequenceAndOptionalStreams) {
  const TempDir dir;
  write_text(dir.path() / "mav0" / "cam0" / "data.csv",
             "#timestamp [ns],filename\r\n100,100.png\r\n\r\n200,200.png\r\n");
  const EurocSequence sequence(dir.path() / "mav0");
  EXPECT_FALSE(sequence.has_stereo());
  EXPECT_FALSE(sequence.has_imu());
  EXPECT_FALSE(sequence.has_ground_truth());
  ASSERT_EQ(sequence.frames().size(), 2u);
  EXPECT_EQ(sequence.frames()[1].timestamp_ns, 200);
  EXPECT_EQ(sequence.frames()[1].path, dir.path() / "mav0" / "cam0" / "data" / "200.png");
  EXPECT_EQ(sequence.frames()[1].csv_line, 4u);
  EXPECT_TRUE(sequence.stereo_pairs().empty());
  EXPECT_FALSE(sequence.camera_calibration(0).has_value());
  EXPECT_THROW(sequence.frames(1), DatasetError);
  EXPECT_THROW(sequence.frames(2), std::invalid_argument);
  expect_dataset_error([&] { sequence.imu(); }, dir.path() / "mav0" / "imu0" / "data.csv");
}

TEST(EurocReader, StereoPairsMatchTimestampsWithinTolerance) {
  const TempDir dir;
  write_text(dir.path() / "mav0" / "cam0" / "data.csv",
             "#timestamp [ns],filename\n1000,a.png\n2000,b.png\n3000,c.png\n4000,d.png\n");
  // cam1 lacks the frame at 2000 and is 5 ns late.
  write_text(dir.path() / "mav0" / "cam1" / "data.csv",
             "#timestamp [ns],filename\n1005,a.png\n3005,c.png\n4005,d.png\n");
  const EurocSequence sequence(dir.path());
  EXPECT_TRUE(sequence.stereo_pairs(0).empty());
  const std::vector<StereoFrame> pairs = sequence.stereo_pairs(10);
  ASSERT_EQ(pairs.size(), 3u);
  EXPECT_EQ(pairs[0].timestamp_ns, 1000);
  EXPECT_EQ(pairs[1].left_index, 2u);
  EXPECT_EQ(pairs[1].right_index, 1u);
  EXPECT_EQ(pairs[2].left_index, 3u);
  EXPECT_EQ(pairs[2].right_index, 2u);
}

TEST(SensorYaml, ReadsRealEurocLayout) {
  const TempDir dir;
  const fs::path file = dir.path() / "sensor.yaml";
  write_text(file,
             "# General sensor definitions.\n"
             "sensor_type: camera\n"
             "comment: VI-Sensor cam0 (MT9M034)\n\n"
             "# Sensor extrinsics wrt. the body-frame.\n"
             "T_BS:\n"
             "  cols: 4\n"
             "  rows: 4\n"
             "  data: [0.0148655429818, -0.999880929698, 0.00414029679422, -0.0216401454975,\n"
             "         0.999557249008, 0.0149672133247, 0.025715529948, -0.064676986768,\n"
             "        -0.0257744366974, 0.00375618835797, 0.999660727178, 0.00981073058949,\n"
             "         0.0, 0.0, 0.0, 1.0]\n\n"
             "# Camera specific definitions.\n"
             "rate_hz: 20\n"
             "resolution: [752, 480]\n"
             "camera_model: pinhole\n"
             "intrinsics: [458.654, 457.296, 367.215, 248.375] #fu, fv, cu, cv\n"
             "distortion_model: radial-tangential\n"
             "distortion_coefficients: [-0.28340811, 0.07395907, 0.00019359, 1.76187114e-05]\n");
  const CameraCalibration calibration = read_camera_yaml(file);
  EXPECT_EQ(calibration.width, 752);
  EXPECT_DOUBLE_EQ(calibration.fy, 457.296);
  EXPECT_DOUBLE_EQ(calibration.cy, 248.375);
  ASSERT_EQ(calibration.distortion.size(), 4u);
  EXPECT_DOUBLE_EQ(calibration.distortion[3], 1.76187114e-05);
  EXPECT_DOUBLE_EQ(calibration.T_BS[3], -0.0216401454975);
  EXPECT_DOUBLE_EQ(calibration.T_BS[8], -0.0257744366974);
  EXPECT_DOUBLE_EQ(calibration.T_BS[15], 1.0);
}

TEST(SensorYaml, ReadsOpenCvStyleFilesAndReportsBadOnes) {
  const TempDir dir;
  const fs::path file = dir.path() / "opencv.yaml";
  write_text(file,
             "%YAML:1.0\n---\n"
             "T_BS: !!opencv-matrix\n"
             "   rows: 4\n   cols: 4\n   dt: d\n"
             "   data: [ 1., 0., 0., 0.5, 0., 1., 0., 0., 0., 0., 1., 0., 0., 0., 0., 1. ]\n"
             "rate_hz: 30\n"
             "resolution: [ 640, 480 ]\n"
             "intrinsics: [ 500., 501., 320., 240. ]\n");
  const CameraCalibration calibration = read_camera_yaml(file);
  EXPECT_EQ(calibration.width, 640);
  EXPECT_DOUBLE_EQ(calibration.fy, 501);
  EXPECT_DOUBLE_EQ(calibration.T_BS[3], 0.5);
  EXPECT_TRUE(calibration.distortion.empty());

  const fs::path bad = dir.path() / "bad.yaml";
  write_text(bad, "resolution: [752, 480]\nintrinsics: [458, 458, oops, 248]\n");
  expect_dataset_error([&] { read_camera_yaml(bad); }, bad, 2);
  const fs::path incomplete = dir.path() / "incomplete.yaml";
  write_text(incomplete, "resolution: [752, 480]\n");
  expect_dataset_error([&] { read_camera_yaml(incomplete); }, incomplete);
}

}  // namespace
}  // namespace orbgpu::io
