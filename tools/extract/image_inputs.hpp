#pragma once
// How orbgpu-extract reads images (which files are images: common/image_files.hpp).
#include <filesystem>

#include <opencv2/core.hpp>

namespace orbgpu::tools {

// cv::imread(path, IMREAD_GRAYSCALE); throws ToolError (usage) when it cannot be decoded.
cv::Mat read_gray_image(const std::filesystem::path& path);

}  // namespace orbgpu::tools
