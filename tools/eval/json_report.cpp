#include "json_report.hpp"

#include <fstream>

#include "common/tool_error.hpp"

namespace orbgpu::eval_tool {
namespace {

using nlohmann::json;

json statistics_json(const std::optional<eval::ErrorStatistics>& s) {
  if (!s) return nullptr;
  return {{"rmse", s->rmse}, {"mean", s->mean}, {"median", s->median}, {"std", s->std},
          {"min", s->min},   {"max", s->max},   {"count", s->count}};
}

json optional_json(const std::optional<double>& value) { return value ? json(*value) : json(nullptr); }

std::string time_unit_text(eval::TimeUnit unit) {
  switch (unit) {
    case eval::TimeUnit::seconds: return "s";
    case eval::TimeUnit::nanoseconds: return "ns";
    case eval::TimeUnit::none: break;
  }
  return "frames";
}

json estimate_json(const EstimateRun& estimate) {
  const eval::Evaluation& e = estimate.evaluation;
  json rotation = json::array();
  for (int r = 0; r < 3; ++r)
    rotation.push_back({e.alignment.rotation(r, 0), e.alignment.rotation(r, 1), e.alignment.rotation(r, 2)});
  json per_length = json::array();
  for (const eval::KittiLengthError& l : e.kitti.per_length)
    per_length.push_back({{"length", l.length}, {"segments", l.segments}, {"t_rel", l.t_rel}, {"r_rel", l.r_rel}});
  return {{"file", estimate.file.path.string()},
          {"format", eval::to_string(estimate.file.format)},
          {"time_unit", time_unit_text(estimate.file.time_unit)},
          {"poses", estimate.file.trajectory.size()},
          {"matched", e.pairs.size()},
          {"scale", e.alignment.scale},
          {"alignment", {{"rotation", rotation},
                         {"translation", {e.alignment.translation.x(), e.alignment.translation.y(),
                                          e.alignment.translation.z()}}}},
          {"ate", statistics_json(e.ate)},
          {"rpe", {{"trans", statistics_json(e.rpe_translation)}, {"rot_deg", statistics_json(e.rpe_rotation_deg)}}},
          {"kitti", {{"t_rel", optional_json(e.kitti.t_rel)},
                     {"r_rel", optional_json(e.kitti.r_rel)},
                     {"segments", e.kitti.segments.size()},
                     {"per_length", per_length}}}};
}

}  // namespace

json json_report(const EvaluationRun& run, const EvalOptions& options) {
  const eval::EvaluationSettings& s = options.settings;
  json estimates = json::array();
  for (const EstimateRun& estimate : run.estimates) estimates.push_back(estimate_json(estimate));
  return {{"tool", "orbgpu-eval"},
          {"units", {{"ate", "m"}, {"rpe.trans", "m"}, {"rpe.rot_deg", "deg"}, {"kitti.t_rel", "%"},
                     {"kitti.r_rel", "deg/100m"}}},
          {"ground_truth", {{"file", options.ground_truth.string()},
                            {"read_from", run.ground_truth.file.path.string()},
                            {"format", run.ground_truth.description()},
                            {"poses", run.ground_truth.file.trajectory.size()}}},
          {"settings", {{"align", eval::to_string(s.alignment)},
                        {"align_first", s.align_first},
                        {"max_diff", s.max_diff},
                        {"body_frame", options.body_frame},
                        {"rpe_delta", s.rpe.delta},
                        {"rpe_unit", eval::to_string(s.rpe.unit)},
                        {"kitti_windows", s.kitti.lengths},
                        {"kitti_step", s.kitti.step}}},
          {"estimates", estimates}};
}

void write_json_report(const std::filesystem::path& file, const EvaluationRun& run, const EvalOptions& options) {
  std::ofstream out(file);
  if (!out) tools::usage_error("cannot write '" + file.string() + "'");
  // Paths are bytes, not necessarily UTF-8: replace what JSON cannot hold instead of failing.
  out << json_report(run, options).dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << '\n';
  out.close();
  if (!out) tools::usage_error("error while writing '" + file.string() + "'");
}

}  // namespace orbgpu::eval_tool
