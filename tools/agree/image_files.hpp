#pragma once
// Which files orbgpu-agree treats as images (the same ones as orbgpu-extract).
#include <filesystem>
#include <vector>

namespace orbgpu::agree {

// jpg, jpeg, png, pgm, ppm, bmp, tif, tiff, in any letter case.
bool has_image_extension(const std::filesystem::path& path);
// The regular files of `dir` with an image extension, sorted by file name.
std::vector<std::filesystem::path> list_images(const std::filesystem::path& dir);

}  // namespace orbgpu::agree
