#pragma once
// Helpers shared by the synthetic-dataset tests.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "support/temp_dir.hpp"
#include "synth/synth_config.hpp"

namespace orbgpu::synth::testing {

/// A fresh directory below the system temp dir, removed again on destruction.
class TempDir : public orbgpu::test::TempDir {
 public:
  TempDir() : orbgpu::test::TempDir("orbgpu_synth_") {}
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
