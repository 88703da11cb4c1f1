// Fuzzes orbgpu::io::read_pgm: any bytes either decode to a non-empty CV_8UC1 image whose pixels
// came from the file, or throw DatasetError.
#include "fuzz_support.hpp"
#include "orbgpu/io/euroc.hpp"

namespace orbgpu::fuzz {

int pgm_reader(const std::uint8_t* data, std::size_t size) {
  const std::filesystem::path file =
      ScratchDir::write("frame.pgm", {reinterpret_cast<const char*>(data), size});
  cv::Mat image;
  try {
    image = io::read_pgm(file);
  } catch (const io::DatasetError&) {
    return 0;
  }
  check(!image.empty() && image.type() == CV_8UC1, "read_pgm returned no 8-bit gray image");
  check(image.total() <= size, "read_pgm returned more pixels than the file has bytes");
  return 0;
}

}  // namespace orbgpu::fuzz

ORBGPU_FUZZ_ENTRY(pgm_reader)
