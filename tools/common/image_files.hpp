#pragma once
// Which files orbgpu-extract and orbgpu-agree treat as images.
#include <filesystem>
#include <vector>

namespace orbgpu::tools {

// jpg, jpeg, png, pgm, ppm, bmp, tif, tiff, in any letter case.
bool has_image_extension(const std::filesystem::path& path);
// The regular files of `dir` with an image extension, sorted by file name; throws ToolError
// (usage) when the folder cannot be listed.
std::vector<std::filesystem::path> list_images(const std::filesystem::path& dir);

}  // namespace orbgpu::tools
