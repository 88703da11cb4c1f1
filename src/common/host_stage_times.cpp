#include "host_stage_times.hpp"

#include <stdexcept>

#include "../cpu_reference/reference_primitives.hpp"
#include "../portable/portable_primitives.hpp"
#include "host_pipeline.hpp"
#include "input_checks.hpp"

namespace orbgpu {

std::vector<std::pair<std::string, double>> profile_host_stages(Backend backend, const ExtractorConfig& config,
                                                                const cv::Mat& image, LappingArea lapping) {
  if (backend == Backend::Cuda) throw std::invalid_argument("profile_host_stages: the Cuda backend runs no host pipeline");
  check_input_image(image, "input image");
  const bool reference = backend == Backend::Reference;
  HostPipeline pipeline(config, reference ? make_reference_primitives() : make_portable_primitives(),
                        reference ? StereoMatcher::Reference : StereoMatcher::Portable);
  HostStageTimes t;
  pipeline.time_stages(&t);
  pipeline.extract(image, lapping);
  constexpr double kMs = 1e3;
  return {{"pyramid", t.pyramid * kMs},         {"fast", t.fast * kMs},
          {"octree", t.octree * kMs},           {"orientation", t.orientation * kMs},
          {"blur", t.blur * kMs},               {"descriptors", t.descriptors * kMs},
          {"assembly", t.assembly * kMs}};
}

}  // namespace orbgpu
