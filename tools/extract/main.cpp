// orbgpu-extract: ORB-SLAM3's ORB extraction of images into dump files (see --help).
#include <chrono>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "common/image_files.hpp"
#include "common/tool_main.hpp"
#include "extract_options.hpp"
#include "extraction_summary.hpp"
#include "image_inputs.hpp"
#include "orbgpu/dump.hpp"
#include "orbgpu/extractor.hpp"
#include "orbgpu/stereo_dump.hpp"
#include "tool_error.hpp"

namespace fs = std::filesystem;

namespace orbgpu::tools {
namespace {

std::vector<fs::path> input_images(const ExtractOptions& o) {
  std::error_code ec;
  const fs::path input(o.input);
  if (!fs::exists(input, ec)) usage_error("no such file or folder: '" + o.input + "'");
  if (!fs::is_directory(input, ec)) return {input};
  if (!o.dump.empty())
    usage_error("--dump takes one image but '" + o.input + "' is a folder; use --dump-dir");
  std::vector<fs::path> images = list_images(input);
  if (images.empty())
    usage_error("no images (jpg, jpeg, png, pgm, ppm, bmp, tif, tiff) in folder '" + o.input + "'");
  return images;
}

void prepare_dump_dir(const std::string& dir) {
  if (dir.empty()) return;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (!fs::is_directory(dir, ec)) usage_error("cannot create the dump folder '" + dir + "'");
}

Extractor make_extractor(const ExtractOptions& o) {
  if (o.backend == Backend::Cuda && !cuda_available())
    usage_error("the cuda backend needs a CUDA device, and none is available (or orbgpu was built without CUDA)");
  try {
    return Extractor(o.config, o.backend);
  } catch (const std::exception& e) {
    usage_error("cannot start the " + to_string(o.backend) + " backend: " + e.what());
  }
}

std::string dump_path(const ExtractOptions& o, const fs::path& image) {
  if (!o.dump.empty()) return o.dump;
  if (!o.dump_dir.empty()) return (fs::path(o.dump_dir) / image.stem()).string() + ".tsv";
  return {};
}

int run_stereo(const ExtractOptions& o, Extractor& extractor) {
  const fs::path left_path(o.stereo[0]), right_path(o.stereo[1]);
  const cv::Mat left = read_gray_image(left_path), right = read_gray_image(right_path);
  if (left.size() != right.size())
    usage_error("'" + o.stereo[0] + "' is " + std::to_string(left.cols) + "x" + std::to_string(left.rows) +
                " but '" + o.stereo[1] + "' is " + std::to_string(right.cols) + "x" + std::to_string(right.rows) +
                "; a rectified pair has equal sizes");
  StereoFeatures pair;
  const auto start = std::chrono::steady_clock::now();
  try {
    pair = extractor.extract_stereo(left, right, o.calibration);
  } catch (const std::exception& e) {
    throw ToolError(kExitExtractionFailed, "stereo extraction failed on '" + o.stereo[0] + "' and '" +
                                               o.stereo[1] + "': " + e.what());
  }
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  if (!o.dump.empty()) {
    try {
      write_stereo_dump(o.dump, pair, left.size(), o.calibration);
    } catch (const std::exception& e) {
      usage_error(e.what());
    }
  }
  if (!o.quiet) {
    int matched = 0;
    for (float u : pair.matches.u_right) matched += u != -1.0f;
    std::cout << left_path.filename().string() << " + " << right_path.filename().string() << ": "
              << left.cols << "x" << left.rows << ", " << pair.left.keypoints.size() << " left and "
              << pair.right.keypoints.size() << " right keypoints, " << matched << " stereo matches, " << ms
              << " ms\n";
  }
  return kExitSuccess;
}

int run(int argc, char** argv) {
  const std::optional<ExtractOptions> parsed = parse_extract_options(argc, argv);
  if (!parsed) return kExitSuccess;
  const ExtractOptions& o = *parsed;
  if (!o.stereo.empty()) {
    Extractor extractor = make_extractor(o);
    return run_stereo(o, extractor);
  }
  const std::vector<fs::path> images = input_images(o);
  prepare_dump_dir(o.dump_dir);
  Extractor extractor = make_extractor(o);

  for (const fs::path& path : images) {
    const cv::Mat img = read_gray_image(path);
    Features features;
    const auto start = std::chrono::steady_clock::now();
    try {
      features = extractor.extract(img, o.lapping);
    } catch (const std::exception& e) {
      throw ToolError(kExitExtractionFailed, "extraction failed on '" + path.string() + "': " + e.what());
    }
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    if (const std::string out = dump_path(o, path); !out.empty()) {
      try {
        write_dump(out, features, img.size());
      } catch (const std::exception& e) {
        usage_error(e.what());
      }
    }
    if (!o.quiet)
      std::cout << extraction_summary(path.filename().string(), img.size(), features, o.config.nlevels, ms) << '\n';
  }
  return kExitSuccess;
}

}  // namespace
}  // namespace orbgpu::tools

int main(int argc, char** argv) {
  using namespace orbgpu::tools;
  return tool_main("orbgpu-extract", kExitExtractionFailed, run, argc, argv);
}
