// The features of a frame as a folder of golden-format dumps records them.
#include <filesystem>

#include "feature_side.hpp"
#include "orbgpu/dump.hpp"
#include "tool_error.hpp"

namespace orbgpu::agree {
namespace {

namespace fs = std::filesystem;

std::string size_text(cv::Size size) { return std::to_string(size.width) + "x" + std::to_string(size.height); }

class DumpSide : public FeatureSide {
 public:
  explicit DumpSide(const std::string& dir) : dir_(dir) {
    std::error_code ec;
    if (!fs::is_directory(dir_, ec)) usage_error("--against: no such folder: '" + dir + "'");
  }

  std::string label() const override { return "dumps in '" + dir_.string() + "'"; }

  // Dumps hold no stereo matches: SideFrame::matches stays empty.
  SideFrame features(const InputFrame& frame) override {
    SideFrame result;
    result.images.resize(frame.images.size());
    for (size_t i = 0; i < frame.images.size(); ++i) result.images[i] = read(frame.images[i]);
    return result;
  }

 private:
  SideResult read(const InputImage& image) const {
    SideResult result;
    const fs::path file = dir_ / image.dump_name;
    std::error_code ec;
    if (!fs::is_regular_file(file, ec)) {
      result.problem = "missing dump file '" + file.string() + "'";
      return result;
    }
    try {
      Dump dump = read_dump(file.string());
      if (!image.gray.empty() && dump.image_size != image.gray.size()) {
        result.problem = "dump '" + file.string() + "' is of a " + size_text(dump.image_size) +
                         " image, but the frame is " + size_text(image.gray.size());
        return result;
      }
      result.features = std::move(dump.features);
    } catch (const std::exception& e) {
      result.problem = std::string("corrupt dump: ") + e.what();
    }
    return result;
  }

  fs::path dir_;
};

}  // namespace

std::unique_ptr<FeatureSide> make_dump_side(const std::string& dir) { return std::make_unique<DumpSide>(dir); }

}  // namespace orbgpu::agree
