// The features of a frame as one of orbgpu's backends extracts them.
#include "feature_side.hpp"
#include "orbgpu/extractor.hpp"
#include "tool_error.hpp"

namespace orbgpu::agree {
namespace {

class BackendSide : public FeatureSide {
 public:
  BackendSide(Backend backend, const ExtractorConfig& config, LappingArea lapping,
              const std::optional<StereoCalibration>& stereo)
      : extractor_(start(backend, config)), lapping_(lapping), stereo_(stereo) {}

  std::string label() const override { return to_string(extractor_.backend()); }

  SideFrame features(const InputFrame& frame) override {
    const std::vector<InputImage>& images = frame.images;
    std::string pair_problem;
    if (images.size() == 2 && images[0].problem.empty() && images[1].problem.empty()) {
      // A stereo pair goes through extract_stereo, the path ORB-SLAM3 adapters use.
      try {
        StereoFeatures pair = stereo_ ? extractor_.extract_stereo(images[0].gray, images[1].gray, *stereo_)
                                      : extractor_.extract_stereo(images[0].gray, images[1].gray, lapping_, lapping_);
        SideFrame result;
        result.images.resize(2);
        result.images[0].features = std::move(pair.left);
        result.images[1].features = std::move(pair.right);
        if (stereo_) result.matches = std::move(pair.matches);
        return result;
      } catch (const std::exception& e) {
        // fall through: extracting one by one tells which image fails
        pair_problem = "the " + label() + " backend could not match the pair: " + e.what();
      }
    }
    SideFrame frame_result;
    if (stereo_ && images.size() == 2)
      frame_result.matches_problem = pair_problem.empty() ? "an image of the pair could not be read" : pair_problem;
    std::vector<SideResult>& results = frame_result.images;
    results.resize(images.size());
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
    return frame_result;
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
  std::optional<StereoCalibration> stereo_;
};

}  // namespace

std::unique_ptr<FeatureSide> make_backend_side(Backend backend, const ExtractorConfig& config, LappingArea lapping,
                                               const std::optional<StereoCalibration>& stereo) {
  return std::make_unique<BackendSide>(backend, config, lapping, stereo);
}

}  // namespace orbgpu::agree
