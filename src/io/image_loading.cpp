#include <opencv2/imgcodecs.hpp>

#include "orbgpu/io/euroc.hpp"

namespace orbgpu::io {

cv::Mat load_gray_image(const std::filesystem::path& file) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(file, error)) {
    throw DatasetError(file, 0, "image file not found");
  }
  cv::Mat image = cv::imread(file.string(), cv::IMREAD_GRAYSCALE);
  if (image.empty()) throw DatasetError(file, 0, "cannot decode image (corrupt or unsupported)");
  if (image.type() != CV_8UC1) throw DatasetError(file, 0, "image is not 8-bit grayscale");
  return image;
}

}  // namespace orbgpu::io
