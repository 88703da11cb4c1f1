// Extracts from the synthetic test vector A of docs/algorithm.md 7 through the orbgpu package and
// checks the result against the reference's hash; also uses orbgpu::agree and orbgpu::io.
// Exits 0 on success.
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include <orbgpu/agreement.hpp>
#include <orbgpu/io/euroc.hpp>
#include <orbgpu/orbgpu.hpp>

namespace {

// Test input A: blocks of 8 pixels with hashed intensities.
cv::Mat block_image() {
  cv::Mat image(480, 752, CV_8UC1);
  for (int y = 0; y < image.rows; ++y) {
    for (int x = 0; x < image.cols; ++x) {
      std::uint32_t h = (static_cast<std::uint32_t>(x / 8) * 2654435761u) ^
                        (static_cast<std::uint32_t>(y / 8) * 2246822519u);
      h ^= h >> 15;
      h *= 2246822519u;
      h ^= h >> 13;
      image.at<std::uint8_t>(y, x) = static_cast<std::uint8_t>(h >> 24);
    }
  }
  return image;
}

// FNV-1a 64 over each keypoint's x, y, size, angle, response, octave and descriptor.
std::uint64_t output_hash(const orbgpu::Features& f) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  const auto add = [&h](const void* data, std::size_t n) {
    const auto* bytes = static_cast<const std::uint8_t*>(data);
    for (std::size_t i = 0; i < n; ++i) h = (h ^ bytes[i]) * 0x100000001b3ull;
  };
  for (std::size_t i = 0; i < f.keypoints.size(); ++i) {
    const cv::KeyPoint& k = f.keypoints[i];
    const float fields[] = {k.pt.x, k.pt.y, k.size, k.angle, k.response};
    add(fields, sizeof fields);
    const std::int32_t octave = k.octave;
    add(&octave, sizeof octave);
    add(f.descriptors.ptr(static_cast<int>(i)), 32);
  }
  return h;
}

bool check(bool ok, const char* what) {
  if (!ok) std::cerr << "consumer: FAILED: " << what << '\n';
  return ok;
}

}  // namespace

int main() {
  const cv::Mat image = block_image();
  orbgpu::Extractor extractor(orbgpu::ExtractorConfig{}, orbgpu::Backend::Reference);
  const orbgpu::Features f = extractor.extract(image, orbgpu::LappingArea{0, 0});

  // The same frame as a PGM, read back through orbgpu::io.
  const std::filesystem::path pgm = std::filesystem::temp_directory_path() / "orbgpu_consumer.pgm";
  {
    std::ofstream out(pgm, std::ios::binary);
    out << "P5\n" << image.cols << ' ' << image.rows << "\n255\n";
    out.write(reinterpret_cast<const char*>(image.data), static_cast<std::streamsize>(image.total()));
  }
  const cv::Mat loaded = orbgpu::io::load_gray_image(pgm);
  std::filesystem::remove(pgm);
  const orbgpu::Features again = extractor.extract(loaded, orbgpu::LappingArea{0, 0});

  // A dump round trip, compared with the agreement library.
  std::istringstream dump(orbgpu::format_dump(f, image.size()));
  const orbgpu::Dump parsed = orbgpu::parse_dump(dump, "consumer dump");
  const orbgpu::FrameAgreement agreement = orbgpu::compare_features(f, parsed.features);

  std::printf("consumer: %zu keypoints, mono %d, hash %016llx, cuda %s\n", f.keypoints.size(),
              f.mono_count, static_cast<unsigned long long>(output_hash(f)),
              orbgpu::cuda_available() ? "available" : "unavailable");
  bool ok = check(f.keypoints.size() == 1004 && f.mono_count == 1004, "1004 keypoints, all mono");
  ok &= check(output_hash(f) == 0x68dc947b3f433c74ull, "the reference's output hash");
  ok &= check(output_hash(again) == output_hash(f), "the PGM read back gives the same output");
  ok &= check(agreement.identical(), "the dump round trip is identical");
  ok &= check(extractor.scales().levels() == 8 && extractor.pyramid().size() == 8, "8 levels");
  return ok ? 0 : 1;
}
