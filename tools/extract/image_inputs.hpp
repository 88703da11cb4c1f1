#pragma once
// How orbgpu-extract reads images (which files are images: common/image_files.hpp).
#include <filesystem>

#include <opencv2/core.hpp>

namespace orbgpu::tools {

// orbgpu::io::load_gray_image (binary PGM always, other formats in builds with
// ORBGPU_IMAGE_CODECS=ON); throws ToolError (usage) naming the file when it cannot be decoded.
cv::Mat read_gray_image(const std::filesystem::path& path);

}  // namespace orbgpu::tools
