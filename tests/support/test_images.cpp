#include "support/test_images.hpp"

#include <cstdlib>
#include <stdexcept>
#include <sys/stat.h>

#include "orbgpu/io/euroc.hpp"

namespace orbgpu::test {
namespace {

ImageDecoder g_decoder = nullptr;

bool exists(const std::string& p) {
  struct stat st;
  return ::stat(p.c_str(), &st) == 0;
}

}  // namespace

void set_image_decoder(ImageDecoder decoder) { g_decoder = decoder; }

std::string image_dir() {
  if (const char* env = std::getenv("ORBGPU_TEST_IMAGE_DIR")) return env;
  return ORBGPU_TEST_IMAGE_DIR;
}

cv::Mat load_image(const std::string& name) { return load_image_from(image_dir(), name); }

cv::Mat load_image_from(const std::string& dir, const std::string& name) {
  const std::string base = dir + "/" + name;
  if (exists(base + ".pgm")) return io::read_pgm(base + ".pgm");
  if (g_decoder) {
    for (const char* ext : {".jpg", ".png"})
      if (exists(base + ext)) return g_decoder(base + ext);
  }
  return {};
}

}  // namespace orbgpu::test
