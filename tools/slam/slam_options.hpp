#pragma once
// The command line of orbgpu-slam.
#include <cstddef>
#include <string>

#include "orbgpu/extractor.hpp"
#include "orbgpu/slam/slam_config.hpp"

namespace orbgpu::tools {

struct SlamOptions {
  std::string sequence;
  std::string out_dir;
  Backend backend = Backend::Reference;
  ExtractorConfig extractor;
  slam::SlamConfig slam;
  bool fps_from_settings = false;
  bool gt = false;
  bool progress = true;
  std::size_t max_frames = 0;  // 0: all
  // "stereo", "stereo-inertial", or "" (stereo-inertial where the sequence has imu0/, else stereo).
  std::string mode;
  std::string vocabulary;  // --vocabulary; empty: the default one
  std::string save_map;    // --save-map: write the map here at the end
  std::string load_map;    // --load-map: start from this map (stereo)
  bool localize = false;   // --localize: track in the loaded map only
  std::string place_recognition = "bow";  // --place-recognition: bow or cnn
  std::string vpr_model;                  // --vpr-model: the .orbnet model of cnn
};

// Returns false when --help was printed; throws ToolError (usage) for bad options.
bool parse_slam_options(int argc, char** argv, SlamOptions& options);

}  // namespace orbgpu::tools
