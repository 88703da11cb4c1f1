#pragma once
// PNG files of the plots; without ORBGPU_IMAGE_CODECS the tool is built without imgcodecs and
// writes no PNG (report.md says so).
#include <filesystem>

#include <opencv2/core.hpp>

namespace orbgpu::eval_tool {

bool can_write_png();

/// Throws tools::ToolError (status 2) if the file cannot be written or PNG output is not built in.
void write_png(const std::filesystem::path& file, const cv::Mat& image);

}  // namespace orbgpu::eval_tool
