#pragma once
// Helpers shared by the synthetic-dataset tests.
#include <atomic>
#include <filesystem>
#include <string>
#include <unistd.h>

#include <gtest/gtest.h>

#include "synth/synth_config.hpp"

namespace orbgpu::synth::testing {

/// A fresh directory below the system temp dir, removed again on destruction.
class TempDir {
 public:
  TempDir() {
    static std::atomic<int> counter{0};
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    const std::string name = info != nullptr ? info->name() : "test";
    path_ = std::filesystem::temp_directory_path() /
            ("orbgpu_synth_" + name + "_" + std::to_string(::getpid()) + "_" +
             std::to_string(counter++));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

/// A short, quick configuration writing into `dir`.
inline SynthConfig short_config(const std::filesystem::path& dir, double duration_s = 0.5) {
  SynthConfig config;
  config.output_dir = dir;
  config.duration_s = duration_s;
  config.seed = 7;
  config.preset = Preset::handheld;
  return config;
}

}  // namespace orbgpu::synth::testing

namespace orbgpu::synth {
/// Readable preset names in test output.
inline void PrintTo(Preset preset, std::ostream* out) { *out << preset_name(preset); }
}  // namespace orbgpu::synth
