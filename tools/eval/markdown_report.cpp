#include "markdown_report.hpp"

#include <fstream>

#include "common/tool_error.hpp"
#include "figures.hpp"
#include "png_output.hpp"
#include "result_table.hpp"

namespace orbgpu::eval_tool {

void write_report_dir(const std::filesystem::path& dir, const EvaluationRun& run, const EvalOptions& options) {
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error) tools::usage_error("cannot create '" + dir.string() + "': " + error.message());
  const std::vector<Figure> figures = write_figures(dir, run);

  const std::filesystem::path file = dir / "report.md";
  std::ofstream out(file);
  if (!out) tools::usage_error("cannot write '" + file.string() + "'");
  out << "# Trajectory evaluation\n\n"
      << "Ground truth: `" << options.ground_truth.string() << "` (" << run.ground_truth.description() << ")\n\n";
  for (std::size_t i = 0; i < run.estimates.size(); ++i) {
    out << "- Estimate " << i + 1 << ": `" << run.estimates[i].file.path.string() << "` ("
        << run.estimates[i].file.description() << ")\n";
  }
  out << "\nSettings: " << settings_text(options, run.ground_truth.file.trajectory.timed()) << ".\n\n"
      << markdown_table(run) << '\n'
      << "ATE: translation error after alignment. RPE: pose pairs along the estimate. t_rel / r_rel: "
         "mean KITTI devkit segment error (n/a when the trajectory is shorter than every window).\n\n";
  if (!can_write_png()) out << "No plots: orbgpu-eval was built with ORBGPU_IMAGE_CODECS=OFF (no PNG output).\n";
  for (const Figure& figure : figures) out << "## " << figure.caption << "\n\n![" << figure.caption << "](" << figure.file << ")\n\n";
  out.close();
  if (!out) tools::usage_error("error while writing '" + file.string() + "'");
}

}  // namespace orbgpu::eval_tool
