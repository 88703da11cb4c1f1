// PNG output when the tools are built with ORBGPU_IMAGE_CODECS=OFF (no imgcodecs).
#include "common/tool_error.hpp"
#include "png_output.hpp"

namespace orbgpu::eval_tool {

bool can_write_png() { return false; }

void write_png(const std::filesystem::path& file, const cv::Mat&) {
  tools::usage_error("cannot write '" + file.string() + "': built with ORBGPU_IMAGE_CODECS=OFF (no PNG output)");
}

}  // namespace orbgpu::eval_tool
