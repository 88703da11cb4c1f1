// orbgpu-agree: how exactly one ORB extractor reproduces another, on your own data (see --help).
#include <iostream>
#include <string>

#include "agree_options.hpp"
#include "common/tool_main.hpp"
#include "comparison_run.hpp"
#include "feature_side.hpp"
#include "frame_source.hpp"
#include "json_report.hpp"
#include "markdown_report.hpp"
#include "stereo_setup.hpp"
#include "summary_table.hpp"
#include "tool_error.hpp"

namespace orbgpu::agree {
namespace {

std::string first_skip_reasons(const AgreementAccumulator& accumulator) {
  std::string reasons;
  const auto& skipped = accumulator.skipped();
  for (size_t i = 0; i < skipped.size() && i < 3; ++i)
    reasons += (i == 0 ? "" : "; ") + skipped[i].name + ": " + skipped[i].reason;
  if (skipped.size() > 3) reasons += "; and " + std::to_string(skipped.size() - 3) + " more";
  return reasons;
}

int run(int argc, char** argv) {
  const std::optional<AgreeOptions> parsed = parse_agree_options(argc, argv);
  if (!parsed) return kExitSuccess;
  const AgreeOptions& options = *parsed;

  const std::unique_ptr<FrameSource> source = open_frame_source(options);
  const StereoSetup stereo = resolve_stereo_setup(options);
  if (!stereo.no_calibration.empty() && !options.quiet)
    std::cerr << "orbgpu-agree: warning: stereo matches not compared, no stereo calibration: " << stereo.no_calibration
              << " (give --fx and --bf)\n";
  const std::unique_ptr<FeatureSide> reference =
      options.against_dir.empty() ? make_backend_side(options.reference, options.config, options.lapping, stereo.calibration)
                                  : make_dump_side(options.against_dir);
  const std::unique_ptr<FeatureSide> candidate =
      make_backend_side(options.candidate, options.config, options.lapping, stereo.calibration);

  const ComparisonRun result = run_comparison(*source, *reference, *candidate, options, stereo);
  if (result.accumulator.frames().empty()) {
    const std::string why = first_skip_reasons(result.accumulator);
    usage_error("no frame could be compared" + (why.empty() ? std::string(" (no frames)") : ": " + why));
  }

  std::cout << summary_table(result, options) << std::flush;
  if (!options.json_path.empty()) write_json_report(options.json_path, result, options);
  if (!options.out_dir.empty()) write_report_dir(options.out_dir, result, options);

  if (options.require_percent && !meets_requirement(result, *options.require_percent)) return kExitBelowRequired;
  return kExitSuccess;
}

}  // namespace
}  // namespace orbgpu::agree

int main(int argc, char** argv) {
  using namespace orbgpu::agree;
  return orbgpu::tools::tool_main("orbgpu-agree", kExitFailed, run, argc, argv);
}
