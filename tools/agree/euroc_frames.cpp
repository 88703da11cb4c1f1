// Frames of one or both cameras of an EuRoC/ASL sequence.
#include <utility>

#include "frame_source.hpp"
#include "orbgpu/io/euroc.hpp"
#include "tool_error.hpp"

namespace orbgpu::agree {
namespace {

class EurocFrames : public FrameSource {
 public:
  EurocFrames(const std::string& root, CameraChoice camera, const FrameSelection& selection)
      : root_(root), sequence_(open(root)), camera_(camera) {
    if (camera_ == CameraChoice::Both) {
      if (!sequence_.has_stereo())
        usage_error("--camera both needs a stereo sequence, and '" + root + "' has no mav0/cam1/data.csv");
      pairs_ = sequence_.stereo_pairs();
      if (pairs_.empty()) usage_error("no cam0/cam1 frames of '" + root + "' share a timestamp");
      indices_ = selected_indices(selection, pairs_.size());
    } else {
      try {
        indices_ = selected_indices(selection, sequence_.frames(camera_index()).size());
      } catch (const io::DatasetError& e) {
        usage_error(e.what());
      }
    }
    if (indices_.empty()) usage_error("--start is past the last frame of '" + root + "'");
  }

  std::string description() const override {
    return "EuRoC sequence '" + root_ + "', " +
           (camera_ == CameraChoice::Both ? std::string("cam0 and cam1") : "cam" + std::to_string(camera_index()));
  }
  std::string kind() const override { return "euroc"; }
  std::optional<std::size_t> frame_count() const override { return indices_.size(); }

  std::optional<InputFrame> next() override {
    if (position_ >= indices_.size()) return std::nullopt;
    const std::size_t index = indices_[position_++];
    InputFrame frame;
    if (camera_ == CameraChoice::Both) {
      frame.images.push_back(image(0, pairs_[index].left_index, "cam0/"));
      frame.images.push_back(image(1, pairs_[index].right_index, "cam1/"));
    } else {
      frame.images.push_back(image(camera_index(), index, ""));
    }
    return frame;
  }

 private:
  static io::EurocSequence open(const std::string& root) {
    try {
      return io::EurocSequence(root);
    } catch (const io::DatasetError& e) {
      usage_error(std::string("cannot read EuRoC sequence: ") + e.what());
    }
  }

  int camera_index() const { return camera_ == CameraChoice::Right ? 1 : 0; }

  InputImage image(int camera, std::size_t index, const std::string& prefix) const {
    const io::ImageFrame& listed = sequence_.frames(camera)[index];
    InputImage image;
    image.name = prefix + listed.path.stem().string();
    image.dump_name = prefix + listed.path.stem().string() + ".tsv";
    try {
      image.gray = sequence_.load_image(camera, index);
    } catch (const std::exception& e) {
      image.problem = e.what();
    }
    return image;
  }

  std::string root_;
  io::EurocSequence sequence_;
  CameraChoice camera_;
  std::vector<io::StereoFrame> pairs_;
  std::vector<std::size_t> indices_;
  std::size_t position_ = 0;
};

}  // namespace

std::unique_ptr<FrameSource> open_euroc_frames(const std::string& root, CameraChoice camera,
                                               const FrameSelection& selection) {
  return std::make_unique<EurocFrames>(root, camera, selection);
}

}  // namespace orbgpu::agree
