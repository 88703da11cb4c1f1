#include "image_inputs.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <string>

#include <opencv2/imgcodecs.hpp>

#include "tool_error.hpp"

namespace orbgpu::tools {

namespace fs = std::filesystem;

bool has_image_extension(const fs::path& path) {
  static const std::array<std::string, 8> kExtensions = {".jpg", ".jpeg", ".png", ".pgm",
                                                         ".ppm", ".bmp",  ".tif", ".tiff"};
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return std::find(kExtensions.begin(), kExtensions.end(), ext) != kExtensions.end();
}

std::vector<fs::path> list_images(const fs::path& dir) {
  std::vector<fs::path> images;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
    if (it->is_regular_file(ec) && has_image_extension(it->path())) images.push_back(it->path());
  if (ec) usage_error("cannot list folder '" + dir.string() + "': " + ec.message());
  std::sort(images.begin(), images.end(),
            [](const fs::path& a, const fs::path& b) { return a.filename().string() < b.filename().string(); });
  return images;
}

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
