// The features of a frame as one of orbgpu's backends extracts them.
#include "feature_side.hpp"
#include "orbgpu/extractor.hpp"
#include "tool_error.hpp"

namespace orbgpu::agree {
namespace {

class BackendSide : public FeatureSide {
 public:
  BackendSide(Backend backend, const ExtractorConfig& config, LappingArea lapping)
      : extractor_(start(backend, config)), lapping_(lapping) {}

  std::string label() const override { return to_string(extractor_.backend()); }

  std::vector<SideResult> features(const InputFrame& frame) override {
    const std::vector<InputImage>& images = frame.images;
    if (images.size() == 2 && images[0].problem.empty() && images[1].problem.empty()) {
      // A stereo pair goes through extract_stereo, the path ORB-SLAM3 adapters use.
      try {
        StereoFeatures pair = extractor_.extract_stereo(images[0].gray, images[1].gray, lapping_, lapping_);
        std::vector<SideResult> results(2);
        results[0].features = std::move(pair.left);
        results[1].features = std::move(pair.right);
        return results;
      } catch (const std::exception&) {
        // fall through: extracting one by one tells which image fails
      }
    }
    std::vector<SideResult> results(images.size());
    for (size_t i = 0; i < images.size(); ++i) {
      if (!images[i].problem.empty()) {
        results[i].problem = images[i].problem;
        continue;
      }
      try {
        results[i].features = extractor_.extract(images[i].gray, lapping_);
      } catch (const std::exception& e) {
        results[i].problem = "the " + label() + " backend failed on '" + images[i].name + "': " + e.what();
      }
    }
    return results;
  }

 private:
  static Extractor start(Backend backend, const ExtractorConfig& config) {
    if (backend == Backend::Cuda && !cuda_available())
      usage_error("the cuda backend needs a CUDA device, and none is available (or orbgpu was built without CUDA)");
    try {
      return Extractor(config, backend);
    } catch (const std::exception& e) {
      usage_error("cannot start the " + to_string(backend) + " backend: " + e.what());
    }
  }

  Extractor extractor_;
  LappingArea lapping_;
};

}  // namespace

std::unique_ptr<FeatureSide> make_backend_side(Backend backend, const ExtractorConfig& config, LappingArea lapping) {
  return std::make_unique<BackendSide>(backend, config, lapping);
}

}  // namespace orbgpu::agree
