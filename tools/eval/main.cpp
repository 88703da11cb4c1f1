// orbgpu-eval: ATE, RPE and KITTI relative error of trajectories against a ground truth (see --help).
#include <algorithm>
#include <exception>
#include <iostream>
#include <string>

#include <opencv2/core/utils/logger.hpp>

#include "common/tool_error.hpp"
#include "eval_options.hpp"
#include "evaluation_run.hpp"
#include "json_report.hpp"
#include "markdown_report.hpp"
#include "result_table.hpp"

namespace orbgpu::eval_tool {
namespace {

constexpr int kExitFailed = 1;

int run(int argc, char** argv) {
  const std::optional<EvalOptions> parsed = parse_eval_options(argc, argv);
  if (!parsed) return 0;
  const EvalOptions& options = *parsed;
  const EvaluationRun result = run_evaluation(options);

  std::cout << "ground truth: " << options.ground_truth.string() << " (" << result.ground_truth.description() << ")\n";
  for (std::size_t i = 0; i < result.estimates.size(); ++i) {
    std::cout << "estimate " << i + 1 << ": " << result.estimates[i].file.path.string() << " ("
              << result.estimates[i].file.description() << ")\n";
  }
  std::cout << settings_text(options, result.ground_truth.file.trajectory.timed()) << "\n\n" << text_table(result);
  const bool kitti_missing = std::any_of(result.estimates.begin(), result.estimates.end(),
                                         [](const EstimateRun& e) { return !e.evaluation.kitti.t_rel; });
  if (kitti_missing) {
    std::cout << "t_rel / r_rel n/a: the trajectory is shorter than the shortest KITTI window ("
              << options.settings.kitti.lengths.front() << " m); --kitti-windows 5:40 scales the windows\n";
  }
  const bool rpe_missing = std::any_of(result.estimates.begin(), result.estimates.end(),
                                       [](const EstimateRun& e) { return !e.evaluation.rpe_translation; });
  if (rpe_missing) std::cout << "RPE n/a: no two matched poses are --rpe-delta apart\n";
  std::cout << std::flush;
  if (!options.json_path.empty()) write_json_report(options.json_path, result, options);
  if (!options.out_dir.empty()) write_report_dir(options.out_dir, result, options);
  return 0;
}

}  // namespace
}  // namespace orbgpu::eval_tool

int main(int argc, char** argv) {
  // The tools' shared tool_main() lives in orbgpu_tool_common, which drags in the whole extractor
  // library; this tool needs only the error convention (tool_error.hpp).
  cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT);
  try {
    return orbgpu::eval_tool::run(argc, argv);
  } catch (const orbgpu::tools::ToolError& e) {
    std::cerr << "orbgpu-eval: error: " << e.what() << '\n';
    return e.status();
  } catch (const std::exception& e) {
    std::cerr << "orbgpu-eval: error: " << e.what() << '\n';
    return orbgpu::eval_tool::kExitFailed;
  }
}
