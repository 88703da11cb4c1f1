#include <algorithm>
#include <cctype>
#include <fstream>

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

// Whether the file starts with the magic of an ASCII PGM, "P2" (read_pgm decodes binary ones).
bool is_ascii_pgm(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  char magic[2] = {};
  return in.read(magic, 2) && magic[0] == 'P' && magic[1] == '2';
}

}  // namespace

cv::Mat load_gray_image(const std::filesystem::path& file) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(file, error)) {
    throw DatasetError(file, 0, "image file not found");
  }
#ifdef ORBGPU_IO_IMAGE_CODECS
  // PGM through the same reader as codec-free builds, except ASCII PGM (P2), which OpenCV reads
  // like every other format.
  if (has_pgm_extension(file) && !is_ascii_pgm(file)) return read_pgm(file);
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
  if (has_pgm_extension(file)) return read_pgm(file);
  throw DatasetError(file, 0, "this build decodes PGM images only (configured with ORBGPU_IMAGE_CODECS=OFF)");
#endif
}

}  // namespace orbgpu::io
