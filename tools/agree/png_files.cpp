// PNG output of the figures through OpenCV's imgcodecs (builds with ORBGPU_IMAGE_CODECS=ON).
#include <opencv2/imgcodecs.hpp>

#include "figures.hpp"
#include "tool_error.hpp"

namespace orbgpu::agree {

bool can_write_png() { return true; }

void write_png(const std::filesystem::path& file, const cv::Mat& img) {
  bool written = false;
  try {
    written = cv::imwrite(file.string(), img);
  } catch (const cv::Exception& e) {
    usage_error("cannot write '" + file.string() + "': " + e.what());
  }
  if (!written) usage_error("cannot write '" + file.string() + "'");
}

}  // namespace orbgpu::agree
