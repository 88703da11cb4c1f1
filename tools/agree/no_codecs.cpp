// What needs OpenCV's imgcodecs or videoio, in builds configured with ORBGPU_IMAGE_CODECS=OFF.
#include "figures.hpp"
#include "frame_source.hpp"
#include "tool_error.hpp"

namespace orbgpu::agree {

bool can_write_png() { return false; }

void write_png(const std::filesystem::path& file, const cv::Mat&) {
  usage_error("cannot write '" + file.string() + "': built with ORBGPU_IMAGE_CODECS=OFF");
}

std::unique_ptr<FrameSource> open_video_frames(const std::string& file, const FrameSelection&) {
  usage_error("'" + file + "' is no image folder, PGM image or EuRoC sequence, and this orbgpu-agree reads "
              "no video (built with ORBGPU_IMAGE_CODECS=OFF)");
}

}  // namespace orbgpu::agree
