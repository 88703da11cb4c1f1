#include "bench_images.hpp"

#include <cstdlib>
#include <filesystem>
#include <map>
#include <mutex>
#include <stdexcept>
#include <string>

#include <opencv2/imgproc.hpp>

#include "orbgpu/io/euroc.hpp"

namespace orbgpu::bench {
namespace {

// The frame in <dir>/<name>.pgm, or an empty Mat where it is missing or unreadable.
cv::Mat load_if_present(const std::string& file) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) return {};
  try {
    return io::read_pgm(file);
  } catch (const io::DatasetError&) {
    return {};
  }
}

std::vector<cv::Mat> sources() {
  const char* env = std::getenv("ORBGPU_BENCH_IMAGE_DIR");
  const std::string dir = env ? env : ORBGPU_BENCH_IMAGE_DIR;
  std::vector<cv::Mat> out;
  for (const char* name : {"left01", "graf1", "building", "home", "baboon", "aloeL", "box_in_scene", "messi5"}) {
    cv::Mat m = load_if_present(dir + "/" + name + ".pgm");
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
