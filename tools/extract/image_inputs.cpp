#include "image_inputs.hpp"

#include <string>

#include <opencv2/imgcodecs.hpp>

#include "tool_error.hpp"

namespace orbgpu::tools {

namespace fs = std::filesystem;

cv::Mat read_gray_image(const fs::path& path) {
  cv::Mat img;
  try {
    img = cv::imread(path.string(), cv::IMREAD_GRAYSCALE);
  } catch (const cv::Exception& e) {
    usage_error("cannot read image '" + path.string() + "': " + e.what());
  }
  if (img.empty()) usage_error("cannot read image '" + path.string() + "' (missing, unreadable or not an image)");
  return img;
}

}  // namespace orbgpu::tools
