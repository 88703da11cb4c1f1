#include "extract_options.hpp"

#include <iostream>
#include <stdexcept>
#include <utility>

#include <CLI/CLI.hpp>

#include "tool_error.hpp"

namespace orbgpu::tools {
namespace {

constexpr const char* kDescription =
    "orbgpu-extract: extracts ORB features exactly as ORB-SLAM3's ORBextractor does, bit for bit,\n"
    "and writes them in orbgpu's dump format, the golden-test format: a header line\n"
    "  # n=<n> monoIndex=<m> w=<cols> h=<rows>\n"
    "then one tab-separated line per keypoint: index, x, y, size, angle, response, octave and the\n"
    "descriptor in hex. Give one image with --dump FILE, or a folder with --dump-dir DIR to write\n"
    "one <stem>.tsv per image (files ending in jpg, jpeg, png, pgm, ppm, bmp, tif or tiff, in name\n"
    "order). Images are read as 8-bit grayscale. The extractor settings default to ORB-SLAM3's\n"
    "EuRoC stereo ones (1200 features, scale 1.2, 8 levels, FAST thresholds 20/7) and can be read\n"
    "from an ORB-SLAM3 settings file with --settings; explicit flags override the file. Without\n"
    "--quiet one summary line per image is printed: size, keypoint count, mono count, count per\n"
    "octave and extraction time.\n";

constexpr const char* kFooter =
    "Example:\n"
    "  orbgpu-extract left.png --settings EuRoC.yaml --lapping 0 0 --dump left.tsv\n"
    "  orbgpu-extract frames/ --backend portable --nfeatures 2000 --dump-dir dumps/\n"
    "\n"
    "Exit status: 0 on success, 1 when an extraction fails, 2 for invalid usage, unreadable\n"
    "inputs, unwritable outputs or an unavailable backend.";

}  // namespace

std::optional<ExtractOptions> parse_extract_options(int argc, char** argv) {
  CLI::App app{kDescription, "orbgpu-extract"};
  app.footer(kFooter);
  app.get_formatter()->column_width(34);

  ExtractOptions options;
  std::string backend_name = "reference";
  std::string settings_path;
  ExtractorConfig flags;  // the values of the flags that are given
  std::pair<int, int> lapping{0, -1};
  bool fused_offsets = false;

  app.add_option("input", options.input, "An image file, or a folder of images")->required()->type_name("IMAGE|IMAGE_DIR");
  CLI::Option* dump = app.add_option("--dump", options.dump, "Write the dump of the single IMAGE to FILE")->type_name("FILE");
  CLI::Option* dump_dir = app.add_option("--dump-dir", options.dump_dir,
                                         "Write <stem>.tsv per image into DIR (created if missing)")->type_name("DIR");
  dump->excludes(dump_dir);
  app.add_option("--backend", backend_name, "reference (OpenCV, ground truth), portable or cuda [default: reference]")
      ->type_name("NAME");
  CLI::Option* nfeatures = app.add_option("--nfeatures", flags.nfeatures, "Number of features, ORBextractor.nFeatures [1200]")->type_name("N");
  CLI::Option* scale = app.add_option("--scale-factor", flags.scale_factor, "Pyramid scale factor, ORBextractor.scaleFactor [1.2]")->type_name("F");
  CLI::Option* nlevels = app.add_option("--nlevels", flags.nlevels, "Pyramid levels, ORBextractor.nLevels [8]")->type_name("N");
  CLI::Option* ini_fast = app.add_option("--ini-fast", flags.ini_th_fast, "Initial FAST threshold, ORBextractor.iniThFAST [20]")->type_name("T");
  CLI::Option* min_fast = app.add_option("--min-fast", flags.min_th_fast, "Fallback FAST threshold, ORBextractor.minThFAST [7]")->type_name("T");
  CLI::Option* lapping_opt = app.add_option("--lapping", lapping,
                                            "Lapping area: keypoints with A <= x <= B go last, reversed [default: none]")
                                 ->type_name("A B");
  app.add_option("--settings", settings_path, "Read the ORBextractor.* keys of an ORB-SLAM3 settings file")
      ->type_name("ORBSLAM3.yaml");
  app.add_flag("--fused-offsets", fused_offsets,
               "Round the descriptor offsets as ORB-SLAM3 built with -march=native on an FMA CPU does");
  app.add_flag("-q,--quiet", options.quiet, "Print nothing but errors");

  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {  // --help
    app.exit(e);
    return std::nullopt;
  } catch (const CLI::ParseError& e) {
    usage_error(e.what());
  }

  try {
    options.backend = parse_backend(backend_name);
  } catch (const std::invalid_argument& e) {
    usage_error(std::string("--backend: ") + e.what());
  }

  ExtractorConfig config;
  if (!settings_path.empty()) {
    try {
      config = load_orbslam3_settings(settings_path, config);
    } catch (const std::exception& e) {
      usage_error(std::string("--settings: ") + e.what());
    }
  }
  if (nfeatures->count() > 0) config.nfeatures = flags.nfeatures;
  if (scale->count() > 0) config.scale_factor = flags.scale_factor;
  if (nlevels->count() > 0) config.nlevels = flags.nlevels;
  if (ini_fast->count() > 0) config.ini_th_fast = flags.ini_th_fast;
  if (min_fast->count() > 0) config.min_th_fast = flags.min_th_fast;
  if (fused_offsets) config.rounding = DescriptorRounding::Fused;
  try {
    config.validate();
  } catch (const std::invalid_argument& e) {
    usage_error(std::string("invalid extractor settings: ") + e.what());
  }
  options.config = config;
  if (lapping_opt->count() > 0) options.lapping = LappingArea{lapping.first, lapping.second};
  return options;
}

}  // namespace orbgpu::tools
