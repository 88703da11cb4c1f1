#include "common/image_files.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <string>

#include "common/tool_error.hpp"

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

}  // namespace orbgpu::tools
