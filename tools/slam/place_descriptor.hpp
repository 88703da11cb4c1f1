#pragma once
// The CNN global descriptor of --place-recognition cnn: the model file read and checked before
// anything runs, on the Cuda backend where --backend cuda and a GPU exist, else on the CPU.
#include <memory>

#include "orbgpu/vpr/global_descriptor.hpp"
#include "slam_options.hpp"

namespace orbgpu::tools {

// Null unless options.place_recognition is "cnn". Throws ToolError (usage) for a missing, corrupt
// or foreign model file and for a model whose input is not an image (1 or 3 channels, at least
// 8 x 8 pixels).
std::unique_ptr<vpr::GlobalDescriptor> load_place_descriptor(const SlamOptions& options);

}  // namespace orbgpu::tools
