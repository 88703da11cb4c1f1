#include "png_output.hpp"

#include <opencv2/imgcodecs.hpp>

#include "common/tool_error.hpp"

namespace orbgpu::eval_tool {

bool can_write_png() { return true; }

void write_png(const std::filesystem::path& file, const cv::Mat& image) {
  bool written = false;
  try {
    written = cv::imwrite(file.string(), image);
  } catch (const cv::Exception& e) {
    tools::usage_error("cannot write '" + file.string() + "': " + e.what());
  }
  if (!written) tools::usage_error("cannot write '" + file.string() + "'");
}

}  // namespace orbgpu::eval_tool
