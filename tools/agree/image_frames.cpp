// Frames of an image folder, or a single image.
#include <filesystem>

#include "frame_source.hpp"
#include "common/image_files.hpp"
#include "orbgpu/io/euroc.hpp"
#include "tool_error.hpp"

namespace orbgpu::agree {
namespace {

namespace fs = std::filesystem;

class ImageFrames : public FrameSource {
 public:
  ImageFrames(const std::string& input, const FrameSelection& selection) : input_(input) {
    std::error_code ec;
    is_folder_ = fs::is_directory(input, ec);
    const std::vector<fs::path> all = is_folder_ ? tools::list_images(input) : std::vector<fs::path>{fs::path(input)};
    if (all.empty()) usage_error("no images (jpg, jpeg, png, pgm, ppm, bmp, tif, tiff) in folder '" + input + "'");
    for (const std::size_t i : selected_indices(selection, all.size())) files_.push_back(all[i]);
    if (files_.empty()) usage_error("--start is past the last image of '" + input + "'");
  }

  std::string description() const override {
    return (is_folder_ ? "image folder '" : "image '") + input_ + "'";
  }
  std::string kind() const override { return is_folder_ ? "folder" : "image"; }
  std::optional<std::size_t> frame_count() const override { return files_.size(); }

  std::optional<InputFrame> next() override {
    if (position_ >= files_.size()) return std::nullopt;
    const fs::path& file = files_[position_++];
    InputImage image;
    image.name = file.filename().string();
    image.dump_name = file.stem().string() + ".tsv";
    try {
      image.gray = io::load_gray_image(file);
    } catch (const io::DatasetError& e) {
      image.problem = e.what();
    }
    return InputFrame{{image}};
  }

 private:
  std::string input_;
  bool is_folder_ = false;
  std::vector<fs::path> files_;
  std::size_t position_ = 0;
};

}  // namespace

std::unique_ptr<FrameSource> open_image_frames(const std::string& folder_or_image,
                                               const FrameSelection& selection) {
  return std::make_unique<ImageFrames>(folder_or_image, selection);
}

}  // namespace orbgpu::agree
