// Fuzzes orbgpu::io::load_gray_image. The first byte picks the file name's extension (the loader
// dispatches on it); the rest is the file. Every input either decodes to a non-empty CV_8UC1
// image or throws DatasetError.
#include <array>

#include "fuzz_support.hpp"
#include "orbgpu/io/euroc.hpp"

namespace orbgpu::fuzz {

int image_loader(const std::uint8_t* data, std::size_t size) {
  static constexpr std::array<const char*, 8> kNames = {
      "frame.pgm", "frame.PGM", "frame.png", "frame.jpg", "frame.bmp", "frame", "frame.Pgm",
      "frame.pgm.png"};
  ByteReader in(data, size);
  const char* name = kNames[in.byte() % kNames.size()];
  const std::filesystem::path file = ScratchDir::write(name, in.rest());
  cv::Mat image;
  try {
    image = io::load_gray_image(file);
  } catch (const io::DatasetError&) {
    return 0;
  }
  check(!image.empty() && image.type() == CV_8UC1, "load_gray_image returned no 8-bit gray image");
  return 0;
}

}  // namespace orbgpu::fuzz

ORBGPU_FUZZ_ENTRY(image_loader)
