#pragma once
// Where orbgpu-agree's frames come from: an EuRoC/ASL sequence, an image folder (or one image)
// or a video file. Frames that cannot be read are returned with the reason, to be skipped.
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "agree_options.hpp"

namespace orbgpu::agree {

struct InputImage {
  std::string name;       // shown in reports: "box.png", "cam0/1403636579763555584", "frame_000012"
  std::string dump_name;  // the dump file of --against, relative to its folder
  cv::Mat gray;           // CV_8UC1; empty when `problem` says why it could not be read
  std::string problem;
};

// One image, or the two images of a stereo pair (extracted together).
struct InputFrame {
  std::vector<InputImage> images;
};

class FrameSource {
 public:
  virtual ~FrameSource() = default;
  // "EuRoC sequence '<path>', cam0", for reports.
  virtual std::string description() const = 0;
  // "euroc", "folder", "image" or "video".
  virtual std::string kind() const = 0;
  // How many frames next() will return, when known in advance.
  virtual std::optional<std::size_t> frame_count() const = 0;
  // The next selected frame, or nothing at the end.
  virtual std::optional<InputFrame> next() = 0;
};

// Throws ToolError (usage) for a missing input, an unreadable CSV or video, an empty folder.
std::unique_ptr<FrameSource> open_frame_source(const AgreeOptions& options);

// The indices start, start + stride, ... below `available`, at most `count` of them.
std::vector<std::size_t> selected_indices(const FrameSelection& selection, std::size_t available);

// The three kinds, opened by open_frame_source.
std::unique_ptr<FrameSource> open_euroc_frames(const std::string& root, CameraChoice camera,
                                               const FrameSelection& selection);
std::unique_ptr<FrameSource> open_image_frames(const std::string& folder_or_image,
                                               const FrameSelection& selection);
std::unique_ptr<FrameSource> open_video_frames(const std::string& file, const FrameSelection& selection);

}  // namespace orbgpu::agree
