// Frames of a video file, decoded with cv::VideoCapture and converted to gray.
#include <algorithm>
#include <cstdio>

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "frame_source.hpp"
#include "tool_error.hpp"

namespace orbgpu::agree {
namespace {

std::string frame_stem(std::size_t index) {
  char stem[32];
  std::snprintf(stem, sizeof stem, "frame_%06zu", index);
  return stem;
}

class VideoFrames : public FrameSource {
 public:
  VideoFrames(const std::string& file, const FrameSelection& selection) : file_(file), selection_(selection) {
    try {
      capture_.open(file);
    } catch (const cv::Exception& e) {
      usage_error("cannot open video '" + file + "': " + e.what());
    }
    if (!capture_.isOpened())
      usage_error("cannot open '" + file + "': not an image, a folder, an EuRoC sequence or a readable video");
    const double reported = capture_.get(cv::CAP_PROP_FRAME_COUNT);
    if (reported > 0) count_ = selected_indices(selection, static_cast<std::size_t>(reported)).size();
  }

  std::string description() const override { return "video '" + file_ + "'"; }
  std::string kind() const override { return "video"; }
  std::optional<std::size_t> frame_count() const override { return count_; }

  std::optional<InputFrame> next() override {
    if (selection_.count >= 0 && returned_ >= static_cast<std::size_t>(selection_.count)) return std::nullopt;
    const std::size_t wanted = static_cast<std::size_t>(selection_.start) +
                               returned_ * static_cast<std::size_t>(selection_.stride);
    while (decoded_ < wanted) {  // frames between the selected ones are only grabbed
      if (!capture_.grab()) return std::nullopt;
      ++decoded_;
    }
    cv::Mat bgr;
    if (!capture_.read(bgr) || bgr.empty()) return std::nullopt;
    ++decoded_;
    ++returned_;
    InputImage image;
    image.name = frame_stem(wanted);
    image.dump_name = image.name + ".tsv";
    if (bgr.channels() == 1)
      image.gray = bgr;
    else if (bgr.channels() == 4)
      cv::cvtColor(bgr, image.gray, cv::COLOR_BGRA2GRAY);
    else
      cv::cvtColor(bgr, image.gray, cv::COLOR_BGR2GRAY);
    if (image.gray.depth() != CV_8U) {
      image.problem = "frame " + std::to_string(wanted) + " of '" + file_ + "' is not 8-bit";
      image.gray.release();
    }
    return InputFrame{{image}};
  }

 private:
  std::string file_;
  FrameSelection selection_;
  cv::VideoCapture capture_;
  std::optional<std::size_t> count_;
  std::size_t decoded_ = 0;
  std::size_t returned_ = 0;
};

}  // namespace

std::unique_ptr<FrameSource> open_video_frames(const std::string& file, const FrameSelection& selection) {
  return std::make_unique<VideoFrames>(file, selection);
}

}  // namespace orbgpu::agree
