// Feeds random small images and settings to orbgpu::Extractor and requires Backend::Portable to
// give exactly what Backend::Reference gives: the same keypoints (every float bit for bit), the
// same descriptors, the same mono count and the same pyramid pixels. Aborts on any difference.
//
// Input layout: width, height (67..226), nfeatures (2 bytes), nlevels, scale factor, iniThFAST,
// minThFAST, flags (rounding, ROI input), lapping begin/end (2 bytes each), then pixels (tiled
// over the image; none means a flat image).
#include <cstring>
#include <sstream>

#include "fuzz_support.hpp"
#include "orbgpu/extractor.hpp"

namespace orbgpu::fuzz {
namespace {

bool same_bits(float a, float b) { return std::memcmp(&a, &b, sizeof a) == 0; }

std::string describe(const cv::KeyPoint& k) {
  std::ostringstream s;
  s.precision(9);
  s << "(" << k.pt.x << ", " << k.pt.y << ") size " << k.size << " angle " << k.angle
    << " response " << k.response << " octave " << k.octave;
  return s.str();
}

float scale_factor_from(std::uint8_t b) {
  // Mostly ORB-SLAM3-like factors (1.004 .. 2.0); with the top bit set anything up to 16.
  if (b & 0x80) return 1.f + static_cast<float>((b & 0x7f) + 1) * (15.f / 128.f);
  return 1.f + static_cast<float>(b + 1) / 128.f;
}

void compare(const Features& ref, const Features& por, const std::string& setting) {
  if (ref.keypoints.size() != por.keypoints.size()) {
    fail(setting + ": reference has " + std::to_string(ref.keypoints.size()) +
         " keypoints, portable " + std::to_string(por.keypoints.size()));
  }
  if (ref.mono_count != por.mono_count) fail(setting + ": mono counts differ");
  for (std::size_t i = 0; i < ref.keypoints.size(); ++i) {
    const cv::KeyPoint& a = ref.keypoints[i];
    const cv::KeyPoint& b = por.keypoints[i];
    if (!same_bits(a.pt.x, b.pt.x) || !same_bits(a.pt.y, b.pt.y) || !same_bits(a.size, b.size) ||
        !same_bits(a.angle, b.angle) || !same_bits(a.response, b.response) ||
        a.octave != b.octave || a.class_id != b.class_id) {
      fail(setting + ": keypoint " + std::to_string(i) + " differs: reference " + describe(a) +
           ", portable " + describe(b));
    }
  }
  if (ref.keypoints.empty()) {
    check(ref.descriptors.empty() && por.descriptors.empty(), "descriptors without keypoints");
    return;
  }
  check(ref.descriptors.type() == CV_8U && por.descriptors.type() == CV_8U &&
            ref.descriptors.size() == por.descriptors.size() &&
            ref.descriptors.rows == static_cast<int>(ref.keypoints.size()) &&
            ref.descriptors.cols == 32,
        "descriptor matrices of the wrong shape");
  for (int r = 0; r < ref.descriptors.rows; ++r) {
    if (std::memcmp(ref.descriptors.ptr(r), por.descriptors.ptr(r), 32) != 0) {
      fail(setting + ": descriptor " + std::to_string(r) + " differs");
    }
  }
}

void compare_pyramids(const std::vector<cv::Mat>& ref, const std::vector<cv::Mat>& por,
                      const std::string& setting) {
  if (ref.size() != por.size()) fail(setting + ": pyramids have different level counts");
  for (std::size_t l = 0; l < ref.size(); ++l) {
    if (ref[l].size() != por[l].size()) fail(setting + ": pyramid level sizes differ");
    for (int y = 0; y < ref[l].rows; ++y) {
      if (std::memcmp(ref[l].ptr(y), por[l].ptr(y), static_cast<std::size_t>(ref[l].cols)) != 0) {
        fail(setting + ": pyramid level " + std::to_string(l) + " differs in row " +
             std::to_string(y));
      }
    }
  }
}

}  // namespace

int extractor_agreement(const std::uint8_t* data, std::size_t size) {
  ByteReader in(data, size);
  const int width = 67 + in.byte() % 160;
  const int height = 67 + in.byte() % 160;
  ExtractorConfig config;
  config.nfeatures = 1 + in.u16() % 3000;
  config.nlevels = 1 + in.byte() % 32;
  config.scale_factor = scale_factor_from(in.byte());
  config.ini_th_fast = in.byte();
  config.min_th_fast = in.byte();
  const std::uint8_t flags = in.byte();
  config.rounding = (flags & 1) ? DescriptorRounding::Fused : DescriptorRounding::Separate;
  const bool roi = (flags & 2) != 0;
  const int span = width + 40;
  LappingArea lapping;
  lapping.begin = in.u16() % span - 20;
  lapping.end = in.u16() % span - 20;

  cv::Mat storage(height + (roi ? 5 : 0), width + (roi ? 7 : 0), CV_8UC1, cv::Scalar(0));
  cv::Mat image = roi ? storage(cv::Rect(3, 2, width, height)) : storage;
  const std::string_view pixels = in.rest();
  if (!pixels.empty()) {
    std::size_t k = 0;
    for (int y = 0; y < height; ++y) {
      std::uint8_t* row = image.ptr<std::uint8_t>(y);
      for (int x = 0; x < width; ++x, ++k) {
        row[x] = static_cast<std::uint8_t>(pixels[k % pixels.size()]);
      }
    }
  }

  std::ostringstream setting;
  setting << width << "x" << height << (roi ? " ROI" : "") << " nfeatures " << config.nfeatures
          << " nlevels " << config.nlevels << " scale " << config.scale_factor << " fast "
          << config.ini_th_fast << "/" << config.min_th_fast << " lapping " << lapping.begin
          << ".." << lapping.end << (flags & 1 ? " fused" : "");

  try {
    config.validate();
  } catch (const std::invalid_argument&) {
    return 0;  // e.g. scale_factor^(nlevels - 1) beyond kMaxLevelScale
  }
  Extractor reference(config, Backend::Reference);
  Extractor portable(config, Backend::Portable);
  const Features ref = reference.extract(image, lapping);
  const Features por = portable.extract(image, lapping);
  compare(ref, por, setting.str());
  compare_pyramids(reference.pyramid(), portable.pyramid(), setting.str());
  return 0;
}

}  // namespace orbgpu::fuzz

ORBGPU_FUZZ_ENTRY(extractor_agreement)
