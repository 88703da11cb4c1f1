#include <algorithm>
#include <cctype>

#include "orbgpu/io/euroc.hpp"

#ifdef ORBGPU_IO_IMAGE_CODECS
#include <opencv2/imgcodecs.hpp>
#endif

namespace orbgpu::io {
namespace {

bool has_pgm_extension(const std::filesystem::path& file) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext == ".pgm";
}

}  // namespace

cv::Mat load_gray_image(const std::filesystem::path& file) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(file, error)) {
    throw DatasetError(file, 0, "image file not found");
  }
  if (has_pgm_extension(file)) return read_pgm(file);
#ifdef ORBGPU_IO_IMAGE_CODECS
  cv::Mat image;
  try {
    image = cv::imread(file.string(), cv::IMREAD_GRAYSCALE);
  } catch (const cv::Exception& e) {
    throw DatasetError(file, 0, std::string("cannot decode image: ") + e.what());
  }
  if (image.empty()) throw DatasetError(file, 0, "cannot decode image (corrupt or unsupported)");
  if (image.type() != CV_8UC1) throw DatasetError(file, 0, "image is not 8-bit grayscale");
  return image;
#else
  throw DatasetError(file, 0, "this build decodes PGM images only (configured with ORBGPU_IMAGE_CODECS=OFF)");
#endif
}

}  // namespace orbgpu::io
