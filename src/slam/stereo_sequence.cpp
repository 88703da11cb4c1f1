#include "orbgpu/slam/stereo_sequence.hpp"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "orbgpu/io/euroc.hpp"

namespace orbgpu::slam {

namespace {

namespace fs = std::filesystem;
using io::DatasetError;

Rigid3 rigid_from(const std::array<double, 16>& m) {
  Rigid3 T;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) T.R(r, c) = m[static_cast<std::size_t>(4 * r + c)];
    T.t(r) = m[static_cast<std::size_t>(4 * r + 3)];
  }
  return T;
}

class EurocStereo final : public StereoSequence {
 public:
  explicit EurocStereo(const fs::path& root) : seq_(root) {
    const fs::path mav0 = seq_.mav0();
    if (!seq_.has_stereo()) throw DatasetError(mav0 / "cam1" / "data.csv", 0, "no cam1: a stereo sequence is needed");
    const auto c0 = seq_.camera_calibration(0);
    if (!c0) throw DatasetError(mav0 / "cam0" / "sensor.yaml", 0, "missing camera calibration");
    const auto c1 = seq_.camera_calibration(1);
    if (!c1) throw DatasetError(mav0 / "cam1" / "sensor.yaml", 0, "missing camera calibration");
    pairs_ = seq_.stereo_pairs(0);
    std::size_t li = 0;
    for (const auto& pair : pairs_) {
      for (; li < pair.left_index; ++li)
        warnings_.push_back("cam0 frame " + std::to_string(seq_.frames(0)[li].timestamp_ns) +
                            " has no cam1 frame with the same timestamp: skipped");
      li = pair.left_index + 1;
    }
    for (; li < seq_.frames(0).size(); ++li)
      warnings_.push_back("cam0 frame " + std::to_string(seq_.frames(0)[li].timestamp_ns) +
                          " has no cam1 frame with the same timestamp: skipped");
    if (pairs_.empty()) throw DatasetError(mav0 / "cam1" / "data.csv", 0, "no cam0/cam1 frames with equal timestamps");
    fps_ = c0->rate_hz > 0 ? c0->rate_hz : 20.0;
    setup_rectification(*c0, *c1);
  }

  std::string description() const override {
    return "EuRoC/ASL " + seq_.mav0().string() + (rectify_ ? " (rectified here)" : " (rectified pinhole)");
  }
  std::size_t size() const override { return pairs_.size(); }
  std::int64_t timestamp_ns(std::size_t i) const override { return pairs_.at(i).timestamp_ns; }
  StereoImages load(std::size_t i) const override {
    const auto& pair = pairs_.at(i);
    StereoImages out{pair.timestamp_ns, seq_.load_image(0, pair.left_index), seq_.load_image(1, pair.right_index)};
    if (rectify_) {
      cv::Mat l, r;
      cv::remap(out.left, l, map0x_, map0y_, cv::INTER_LINEAR);
      cv::remap(out.right, r, map1x_, map1y_, cv::INTER_LINEAR);
      out.left = l;
      out.right = r;
    }
    if (out.left.cols != camera_.width || out.left.rows != camera_.height || out.right.size() != out.left.size())
      throw DatasetError(seq_.frames(0)[pair.left_index].path, 0, "image size differs from the calibration");
    return out;
  }

 private:
  void setup_rectification(const io::CameraCalibration& c0, const io::CameraCalibration& c1) {
    const Rigid3 B0 = rigid_from(c0.T_BS), B1 = rigid_from(c1.T_BS);
    const Rigid3 T10 = B1.inverse() * B0;  // cam0 -> cam1
    const auto zero = [](const std::vector<double>& d) {
      for (const double v : d)
        if (v != 0) return false;
      return true;
    };
    const bool rectified = c0.fx == c1.fx && c0.fy == c1.fy && c0.cx == c1.cx && c0.cy == c1.cy &&
                           zero(c0.distortion) && zero(c1.distortion) && c0.width == c1.width &&
                           c0.height == c1.height && (T10.R - Eigen::Matrix3d::Identity()).norm() < 1e-9 &&
                           std::abs(T10.t.y()) < 1e-9 && std::abs(T10.t.z()) < 1e-9 && T10.t.x() < 0;
    camera_.width = c0.width;
    camera_.height = c0.height;
    if (rectified) {
      camera_.fx = c0.fx;
      camera_.fy = c0.fy;
      camera_.cx = c0.cx;
      camera_.cy = c0.cy;
      camera_.bf = -T10.t.x() * c0.fx;
      body_from_cam0_ = B0;
      camera_.validate();
      return;
    }
    rectify_ = rectified_here_ = true;
    const cv::Mat K0 = (cv::Mat_<double>(3, 3) << c0.fx, 0, c0.cx, 0, c0.fy, c0.cy, 0, 0, 1);
    const cv::Mat K1 = (cv::Mat_<double>(3, 3) << c1.fx, 0, c1.cx, 0, c1.fy, c1.cy, 0, 0, 1);
    const cv::Mat D0(c0.distortion, true), D1(c1.distortion, true);
    cv::Mat R(3, 3, CV_64F), T(3, 1, CV_64F);
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) R.at<double>(r, c) = T10.R(r, c);
      T.at<double>(r) = T10.t(r);
    }
    cv::Mat R0, R1, P0, P1, Q;
    const cv::Size size(c0.width, c0.height);
    cv::stereoRectify(K0, D0, K1, D1, size, R, T, R0, R1, P0, P1, Q, cv::CALIB_ZERO_DISPARITY, 0, size);
    cv::initUndistortRectifyMap(K0, D0, R0, P0, size, CV_32F, map0x_, map0y_);
    cv::initUndistortRectifyMap(K1, D1, R1, P1, size, CV_32F, map1x_, map1y_);
    camera_.fx = P0.at<double>(0, 0);
    camera_.fy = P0.at<double>(1, 1);
    camera_.cx = P0.at<double>(0, 2);
    camera_.cy = P0.at<double>(1, 2);
    camera_.bf = -P1.at<double>(0, 3);
    // Rectified cam0 = R0 * cam0: body <- rectified = B0 * R0^T.
    Rigid3 rect;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) rect.R(r, c) = R0.at<double>(c, r);
    body_from_cam0_ = B0 * rect;
    camera_.validate();
  }

  io::EurocSequence seq_;
  std::vector<io::StereoFrame> pairs_;
  bool rectify_ = false;
  cv::Mat map0x_, map0y_, map1x_, map1y_;
};

class KittiStereo final : public StereoSequence {
 public:
  explicit KittiStereo(const fs::path& root) : root_(root) {
    const fs::path calib = root / "calib.txt";
    std::ifstream in(calib);
    if (!in) throw DatasetError(calib, 0, "cannot read the calibration");
    std::string line;
    std::vector<double> P0, P1;
    std::size_t n = 0;
    while (std::getline(in, line)) {
      ++n;
      std::istringstream ss(line);
      std::string key;
      ss >> key;
      std::vector<double>* target = key == "P0:" ? &P0 : key == "P1:" ? &P1 : nullptr;
      if (!target) continue;
      double v;
      while (ss >> v) target->push_back(v);
      if (target->size() != 12) throw DatasetError(calib, n, key + " needs 12 numbers");
    }
    if (P0.empty() || P1.empty()) throw DatasetError(calib, 0, "P0 and P1 are required");
    const fs::path times = root / "times.txt";
    std::ifstream tin(times);
    if (!tin) throw DatasetError(times, 0, "cannot read the frame times");
    n = 0;
    while (std::getline(tin, line)) {
      ++n;
      if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
      try {
        timestamps_.push_back(std::llround(std::stod(line) * 1e9));
      } catch (const std::exception&) {
        throw DatasetError(times, n, "not a time in seconds: " + line);
      }
    }
    if (timestamps_.empty()) throw DatasetError(times, 0, "no frames");
    const cv::Mat first = load_gray(0, 0);
    camera_.width = first.cols;
    camera_.height = first.rows;
    camera_.fx = P0[0];
    camera_.cx = P0[2];
    camera_.fy = P0[5];
    camera_.cy = P0[6];
    camera_.bf = -P1[3];
    camera_.validate();
    fps_ = 10.0;
  }
  std::string description() const override { return "KITTI odometry " + root_.string(); }
  std::size_t size() const override { return timestamps_.size(); }
  std::int64_t timestamp_ns(std::size_t i) const override { return timestamps_.at(i); }
  StereoImages load(std::size_t i) const override { return {timestamps_.at(i), load_gray(0, i), load_gray(1, i)}; }

 private:
  cv::Mat load_gray(int cam, std::size_t i) const {
    char name[32];
    std::snprintf(name, sizeof(name), "%06zu.png", i);
    return io::load_gray_image(root_ / ("image_" + std::to_string(cam)) / name);
  }
  fs::path root_;
  std::vector<std::int64_t> timestamps_;
};

}  // namespace

std::unique_ptr<StereoSequence> StereoSequence::open(const fs::path& folder) {
  if (fs::is_directory(folder / "mav0") || folder.filename() == "mav0") return std::make_unique<EurocStereo>(folder);
  if (fs::exists(folder / "calib.txt") || fs::exists(folder / "times.txt")) return std::make_unique<KittiStereo>(folder);
  throw std::invalid_argument(folder.string() + " is neither an EuRoC/ASL folder (mav0/) nor a KITTI sequence (calib.txt, times.txt)");
}

}  // namespace orbgpu::slam
