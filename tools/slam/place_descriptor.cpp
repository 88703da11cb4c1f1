#include "place_descriptor.hpp"

#include <exception>
#include <string>

#include "common/tool_error.hpp"
#include "orbgpu/vpr/network.hpp"

namespace orbgpu::tools {

namespace {
constexpr int kMinInputSide = 8;
}

std::unique_ptr<vpr::GlobalDescriptor> load_place_descriptor(const SlamOptions& options) {
  if (options.place_recognition != "cnn") return nullptr;
  const std::string what = "--vpr-model " + options.vpr_model;
  vpr::Network network;
  try {
    network = vpr::load_network(options.vpr_model);
  } catch (const std::exception& e) {
    usage_error(what + ": " + e.what());
  }
  const vpr::Shape& in = network.input;
  if ((in.channels != 1 && in.channels != 3) || in.height < kMinInputSide || in.width < kMinInputSide)
    usage_error(what + ": the model's input (" + std::to_string(in.channels) + " x " + std::to_string(in.height) + " x " +
                std::to_string(in.width) + ") is not an image: it must have 1 or 3 channels and at least " +
                std::to_string(kMinInputSide) + " x " + std::to_string(kMinInputSide) + " pixels");
  const bool gpu = options.backend == Backend::Cuda && vpr::cuda_descriptor_available();
  try {
    return vpr::make_global_descriptor(std::move(network),
                                       gpu ? vpr::DescriptorBackend::CudaFp32 : vpr::DescriptorBackend::Cpu);
  } catch (const std::exception& e) {
    usage_error(what + ": " + e.what());
  }
}

}  // namespace orbgpu::tools
