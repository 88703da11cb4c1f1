#include "bench_images.hpp"

#include <cstdlib>
#include <fstream>
#include <map>
#include <mutex>
#include <stdexcept>
#include <string>

#include <opencv2/imgproc.hpp>

namespace orbgpu::bench {
namespace {

cv::Mat read_pgm(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string magic;
  int w = 0, h = 0, maxval = 0;
  if (!(in >> magic >> w >> h >> maxval) || magic != "P5" || maxval != 255) return {};
  in.get();
  cv::Mat img(h, w, CV_8UC1);
  in.read(reinterpret_cast<char*>(img.data), static_cast<std::streamsize>(w) * h);
  return in ? img : cv::Mat();
}

std::vector<cv::Mat> sources() {
  const char* env = std::getenv("ORBGPU_BENCH_IMAGE_DIR");
  const std::string dir = env ? env : ORBGPU_BENCH_IMAGE_DIR;
  std::vector<cv::Mat> out;
  for (const char* name : {"left01", "graf1", "building", "home", "baboon", "aloeL", "box_in_scene", "messi5"}) {
    cv::Mat m = read_pgm(dir + "/" + name + ".pgm");
    if (!m.empty()) out.push_back(m);
  }
  if (out.empty())
    throw std::runtime_error("no benchmark images in " + dir +
                             " (run orbgpu_pack_pgm on the opencv-doc samples, or set ORBGPU_BENCH_IMAGE_DIR)");
  return out;
}

}  // namespace

const std::vector<cv::Mat>& frames(cv::Size size) {
  static std::mutex mutex;
  static std::map<std::pair<int, int>, std::vector<cv::Mat>> cache;
  const std::lock_guard<std::mutex> lock(mutex);
  auto& f = cache[{size.width, size.height}];
  if (f.empty()) {
    static const std::vector<cv::Mat> src = sources();
    for (const cv::Mat& s : src) {
      cv::Mat r;
      cv::resize(s, r, size, 0, 0, size.area() < s.size().area() ? cv::INTER_AREA : cv::INTER_LINEAR);
      f.push_back(r);
    }
  }
  return f;
}

}  // namespace orbgpu::bench
