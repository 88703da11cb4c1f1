#pragma once
// All settings of a synthetic sequence (the command-line options of orbgpu-synth).
#include <cstdint>
#include <filesystem>

#include "synth/texture.hpp"
#include "synth/timeline.hpp"
#include "synth/trajectory.hpp"

namespace orbgpu::synth {

struct SynthConfig {
  std::filesystem::path output_dir;
  double duration_s = 10.0;
  std::uint64_t seed = 1;
  Preset preset = Preset::handheld;
  int width = 752;
  int height = 480;
  double camera_rate_hz = 20.0;
  double imu_rate_hz = 200.0;
  int cameras = 2;                  ///< 1 (cam0) or 2 (rectified stereo)
  double noise_sigma = 2.0;         ///< image noise, grey levels
  bool blur = true;                 ///< motion blur and slight defocus
  double defocus_sigma_px = 0.6;
  double exposure_time_s = 0.005;   ///< motion blur length
  double exposure_variation = 0.1;  ///< relative amplitude of the slow gain change
  bool imu_noise = true;            ///< false: exact IMU, zero biases
  std::int64_t start_timestamp_ns = kDefaultStartNs;
  std::filesystem::path texture_dir = kDefaultTextureDir;
  unsigned threads = 0;             ///< 0: one per hardware thread
  bool overwrite = false;           ///< replace an existing output_dir/mav0

  /// Throws std::invalid_argument naming the first bad setting.
  void validate() const;
};

}  // namespace orbgpu::synth
