#pragma once
// The five ORB-SLAM3 extractor settings, plus the one build choice of the reference that
// changes output bits.
#include <string>

namespace orbgpu {

// How the ORB-SLAM3 build you compare against rounds the rotated BRIEF offsets (algorithm 3.9).
enum class DescriptorRounding {
  Separate,  // built with -ffp-contract=off or without FMA (the golden dumps; the default)
  Fused,     // the default CMake Release build, -O3 -march=native on an FMA-capable CPU
};

struct ExtractorConfig {
  int nfeatures = 1200;      // ORBextractor.nFeatures
  float scale_factor = 1.2f; // ORBextractor.scaleFactor
  int nlevels = 8;           // ORBextractor.nLevels
  int ini_th_fast = 20;      // ORBextractor.iniThFAST
  int min_th_fast = 7;       // ORBextractor.minThFAST
  DescriptorRounding rounding = DescriptorRounding::Separate;

  // Throws std::invalid_argument naming the first bad setting: nfeatures in [1, 1000000],
  // scale_factor finite and in (1, 16], nlevels in [1, 32], thresholds in [0, 255], and the top
  // level's scale, scale_factor^(nlevels - 1), at most kMaxLevelScale.
  void validate() const;

  // The largest image side orbgpu accepts; a level scaled down further is empty for every image.
  static constexpr float kMaxLevelScale = 32768.f;
};

// Reads the ORBextractor.* keys of an ORB-SLAM3 settings file (YAML, as cv::FileStorage reads
// it); keys that are absent keep the values of `defaults`. Throws std::runtime_error when the
// file cannot be read, std::invalid_argument when a value is out of range.
ExtractorConfig load_orbslam3_settings(const std::string& path, ExtractorConfig defaults = {});

}  // namespace orbgpu
