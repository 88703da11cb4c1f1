#pragma once
// Stereo input of the SLAM system: an EuRoC/ASL folder (cam0 + cam1 with sensor.yaml; pairs of
// equal timestamps; rectified with OpenCV unless the pair already is rectified pinhole stereo)
// or a KITTI odometry sequence (calib.txt, times.txt, image_0/, image_1/).
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "orbgpu/slam/rigid.hpp"
#include "orbgpu/slam/stereo_camera.hpp"

namespace orbgpu::slam {

struct StereoImages {
  std::int64_t timestamp_ns = 0;
  cv::Mat left, right;  // rectified, CV_8UC1
};

class StereoSequence {
 public:
  virtual ~StereoSequence() = default;
  // Detects the layout; throws orbgpu::io::DatasetError (missing calibration, unreadable
  // lists) or std::invalid_argument (neither layout) with a message naming the file.
  static std::unique_ptr<StereoSequence> open(const std::filesystem::path& folder);

  virtual std::string description() const = 0;
  virtual std::size_t size() const = 0;
  // Throws orbgpu::io::DatasetError when an image is missing or corrupt (the caller reports the
  // frame as skipped).
  virtual StereoImages load(std::size_t index) const = 0;
  virtual std::int64_t timestamp_ns(std::size_t index) const = 0;
  const StereoCamera& camera() const { return camera_; }
  double fps() const { return fps_; }
  // Frames of the input that have no partner (unequal left/right timestamps), for the report.
  const std::vector<std::string>& warnings() const { return warnings_; }
  // Body <- rectified cam0 (EuRoC), identity for KITTI.
  const Rigid3& body_from_cam0() const { return body_from_cam0_; }
  // Whether the images are rectified by this reader (EuRoC cameras that are not yet rectified).
  bool rectified_here() const { return rectified_here_; }

 protected:
  StereoCamera camera_;
  double fps_ = 20;
  std::vector<std::string> warnings_;
  Rigid3 body_from_cam0_;
  bool rectified_here_ = false;
};

}  // namespace orbgpu::slam
