// Binary 8-bit PGM (P5) decoding without OpenCV's imgcodecs, so builds configured with
// ORBGPU_IMAGE_CODECS=OFF (small enough to carry to a GPU machine) still read frames.
#include <cctype>
#include <fstream>
#include <limits>

#include "orbgpu/io/euroc.hpp"

namespace orbgpu::io {
namespace {

// Skips whitespace and '#' comments between header fields, as the netpbm format allows.
void skip_separators(std::istream& in) {
  for (int c = in.peek(); c != EOF; c = in.peek()) {
    if (c == '#') {
      in.ignore(std::numeric_limits<std::streamsize>::max(), '\n');
    } else if (std::isspace(c)) {
      in.get();
    } else {
      return;
    }
  }
}

long read_header_number(std::istream& in, const std::filesystem::path& file, const char* field) {
  skip_separators(in);
  long value = -1;
  if (!std::isdigit(in.peek()) || !(in >> value)) {
    throw DatasetError(file, 0, std::string("corrupt PGM header: cannot read the ") + field);
  }
  return value;
}

}  // namespace

cv::Mat read_pgm(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw DatasetError(file, 0, "cannot open image file");
  char magic[2] = {};
  if (!in.read(magic, 2) || magic[0] != 'P' || magic[1] != '5') {
    throw DatasetError(file, 0, "not a binary PGM (P5) image");
  }
  constexpr long kMaxSide = 1L << 15;
  const long width = read_header_number(in, file, "width");
  const long height = read_header_number(in, file, "height");
  const long maxval = read_header_number(in, file, "maximum value");
  if (width <= 0 || height <= 0 || width > kMaxSide || height > kMaxSide) {
    throw DatasetError(file, 0, "PGM size " + std::to_string(width) + "x" + std::to_string(height) +
                                    " is outside 1..32768");
  }
  if (maxval <= 0 || maxval > 255) {
    throw DatasetError(file, 0, "PGM maximum value " + std::to_string(maxval) + " is not 8-bit");
  }
  if (!std::isspace(in.get())) throw DatasetError(file, 0, "corrupt PGM header");
  cv::Mat image(static_cast<int>(height), static_cast<int>(width), CV_8UC1);
  in.read(reinterpret_cast<char*>(image.data), static_cast<std::streamsize>(width * height));
  if (!in) throw DatasetError(file, 0, "truncated PGM: fewer pixels than its header declares");
  return image;
}

}  // namespace orbgpu::io
