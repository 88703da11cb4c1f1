#include "image_inputs.hpp"

#include "orbgpu/io/euroc.hpp"
#include "tool_error.hpp"

namespace orbgpu::tools {

cv::Mat read_gray_image(const std::filesystem::path& path) {
  try {
    return io::load_gray_image(path);
  } catch (const io::DatasetError& e) {
    usage_error(std::string("cannot read image ") + e.what());
  }
}

}  // namespace orbgpu::tools
