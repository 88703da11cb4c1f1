// orbgpu_soak: many frames through one Extractor; host RSS and device memory must stay flat and
// a frame repeated at the start and the end must give identical output (docs/reliability.md).
//
//   orbgpu_soak [--backend cuda] [--frames 10000] [--width 752 --height 480]
//               [--max-host-growth-mib 8] [--max-device-growth-mib 2]
// Exit status: 0 flat and identical, 1 growth or mismatch, 2 bad arguments or an error.
#include <cstdint>
#include <cstdio>
#include <exception>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <opencv2/imgproc.hpp>

#include "memory_probe.hpp"
#include "orbgpu/dump.hpp"
#include "orbgpu/extractor.hpp"

namespace orbgpu::soak {
namespace {

struct Options {
  std::string backend = "reference";
  long frames = 10000;
  int width = 752;
  int height = 480;
  double max_host_growth_mib = 8;
  double max_device_growth_mib = 2;
  int distinct_frames = 8;
  long inject_leak_kib = 0;  // test of the growth check: keep this much per frame
};

cv::Mat textured_frame(int width, int height, int seed) {
  cv::Mat image(height, width, CV_8UC1);
  cv::RNG rng(static_cast<std::uint64_t>(seed) + 1);
  rng.fill(image, cv::RNG::UNIFORM, 0, 256);
  cv::GaussianBlur(image, image, cv::Size(5, 5), 1.5);
  for (int i = 0; i < 80; ++i) {
    const cv::Point corner(rng.uniform(0, width), rng.uniform(0, height));
    const cv::Size size(rng.uniform(5, 80), rng.uniform(5, 80));
    cv::rectangle(image, cv::Rect(corner, size), cv::Scalar(rng.uniform(0, 256)), cv::FILLED);
  }
  return image;
}

void report(const char* when, long frame, const MemorySample& s) {
  std::printf("%-6s frame %7ld  host RSS %12s", when, frame, mib(s.host_rss).c_str());
  if (s.device_available) std::printf("  device in use %12s", mib(s.device_used).c_str());
  std::printf("\n");
  std::fflush(stdout);
}

// Signed growth in MiB from `a` to `b`.
double growth_mib(std::size_t a, std::size_t b) {
  return (static_cast<double>(b) - static_cast<double>(a)) / (1024.0 * 1024.0);
}

int run(const Options& o) {
  Extractor extractor(ExtractorConfig{}, parse_backend(o.backend));
  std::vector<cv::Mat> frames;
  for (int i = 0; i < o.distinct_frames; ++i) frames.push_back(textured_frame(o.width, o.height, i));
  const LappingArea lapping = LappingArea::monocular();
  std::vector<std::unique_ptr<char[]>> injected;

  // Frame 0 first: its output is compared with the same frame's at the end. Buffers are
  // allocated by this first call, so memory is measured from here on.
  const std::string first = format_dump(extractor.extract(frames[0], lapping), frames[0].size());
  const MemorySample start = sample_memory();
  report("start", 1, start);
  MemorySample middle = start;
  std::size_t keypoints = 0;
  for (long f = 1; f < o.frames; ++f) {
    keypoints += extractor.extract(frames[static_cast<std::size_t>(f) % frames.size()], lapping)
                     .keypoints.size();
    if (o.inject_leak_kib > 0) {
      injected.emplace_back(new char[static_cast<std::size_t>(o.inject_leak_kib) * 1024]);
      for (long k = 0; k < o.inject_leak_kib * 1024; k += 4096) injected.back()[k] = 1;
    }
    if (f == o.frames / 2) {
      middle = sample_memory();
      report("middle", f + 1, middle);
    }
  }
  const std::string last = format_dump(extractor.extract(frames[0], lapping), frames[0].size());
  const MemorySample end = sample_memory();
  report("end", o.frames + 1, end);

  int status = 0;
  std::printf("%ld frames on the %s backend, %.1f keypoints per frame\n", o.frames + 1,
              to_string(extractor.backend()).c_str(),
              static_cast<double>(keypoints) / static_cast<double>(o.frames > 1 ? o.frames - 1 : 1));
  if (first != last) {
    std::printf("FAIL: frame 0 gave different output at the end than at the start\n");
    status = 1;
  } else {
    std::printf("ok: frame 0 gave identical output at the start and the end\n");
  }
  const double host = growth_mib(start.host_rss, end.host_rss);
  if (host > o.max_host_growth_mib) {
    std::printf("FAIL: host RSS grew by %.2f MiB (limit %.2f)\n", host, o.max_host_growth_mib);
    status = 1;
  } else {
    std::printf("ok: host RSS changed by %.2f MiB (limit %.2f)\n", host, o.max_host_growth_mib);
  }
  if (end.device_available) {
    const double device = growth_mib(start.device_used, end.device_used);
    if (device > o.max_device_growth_mib) {
      std::printf("FAIL: device memory in use grew by %.2f MiB (limit %.2f)\n", device,
                  o.max_device_growth_mib);
      status = 1;
    } else {
      std::printf("ok: device memory in use changed by %.2f MiB (limit %.2f)\n", device,
                  o.max_device_growth_mib);
    }
  } else {
    std::printf("device memory: not measured (no CUDA device or a build without CUDA)\n");
  }
  return status;
}

}  // namespace
}  // namespace orbgpu::soak

int main(int argc, char** argv) {
  orbgpu::soak::Options o;
  CLI::App app{"Runs many frames through one orbgpu::Extractor and checks that host and device "
               "memory stay flat and that a repeated frame gives identical output."};
  app.add_option("--backend", o.backend, "reference, portable or cuda")->capture_default_str();
  app.add_option("--frames", o.frames, "frames after the first")
      ->check(CLI::Range(2L, 100000000L))->capture_default_str();
  app.add_option("--width", o.width)->check(CLI::Range(67, 8192))->capture_default_str();
  app.add_option("--height", o.height)->check(CLI::Range(67, 8192))->capture_default_str();
  app.add_option("--distinct-frames", o.distinct_frames, "different synthetic frames cycled")
      ->check(CLI::Range(1, 64))->capture_default_str();
  app.add_option("--max-host-growth-mib", o.max_host_growth_mib)->capture_default_str();
  app.add_option("--max-device-growth-mib", o.max_device_growth_mib)->capture_default_str();
  app.add_option("--inject-leak-kib", o.inject_leak_kib,
                 "keep this many KiB per frame (tests that the growth check fails)")
      ->check(CLI::Range(0L, 1024L));
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
    return orbgpu::soak::run(o);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "orbgpu_soak: %s\n", e.what());
    return 2;
  }
}
