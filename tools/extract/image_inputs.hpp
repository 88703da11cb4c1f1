#pragma once
// Which files orbgpu-extract treats as images, and how it reads them.
#include <filesystem>
#include <vector>

#include <opencv2/core.hpp>

namespace orbgpu::tools {

// jpg, jpeg, png, pgm, ppm, bmp, tif, tiff, in any letter case.
bool has_image_extension(const std::filesystem::path& path);
// The regular files of `dir` with an image extension, sorted by file name.
std::vector<std::filesystem::path> list_images(const std::filesystem::path& dir);
// cv::imread(path, IMREAD_GRAYSCALE); throws ToolError (usage) when it cannot be decoded.
cv::Mat read_gray_image(const std::filesystem::path& path);

}  // namespace orbgpu::tools
