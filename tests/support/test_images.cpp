#include "support/test_images.hpp"

#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <sys/stat.h>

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

cv::Mat read_pgm(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open " + path);
  std::string magic;
  int w = 0, h = 0, maxval = 0;
  in >> magic >> w >> h >> maxval;
  if (magic != "P5" || w <= 0 || h <= 0 || maxval != 255) throw std::runtime_error("not an 8-bit binary PGM: " + path);
  in.get();
  cv::Mat img(h, w, CV_8UC1);
  in.read(reinterpret_cast<char*>(img.data), static_cast<std::streamsize>(w) * h);
  if (!in) throw std::runtime_error("truncated PGM: " + path);
  return img;
}

cv::Mat load_image(const std::string& name) {
  const std::string base = image_dir() + "/" + name;
  if (exists(base + ".pgm")) return read_pgm(base + ".pgm");
  if (g_decoder) {
    for (const char* ext : {".jpg", ".png"})
      if (exists(base + ext)) return g_decoder(base + ext);
  }
  return {};
}

}  // namespace orbgpu::test
