#include "result_table.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <vector>

#include "estimate_labels.hpp"

namespace orbgpu::eval_tool {
namespace {

using Row = std::vector<std::string>;

std::string fixed(double value, int decimals) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  return buffer;
}

std::string optional_fixed(const std::optional<double>& value, int decimals) {
  return value ? fixed(*value, decimals) : "n/a";
}

Row header() {
  return {"estimate", "matched", "scale", "ATE rmse [m]", "mean", "median", "std", "min", "max",
          "RPE trans rmse [m]", "RPE rot rmse [deg]", "t_rel [%]", "r_rel [deg/100m]"};
}

Row row(const EvaluationRun& run, std::size_t index) {
  const eval::Evaluation& e = run.estimates[index].evaluation;
  const auto rpe = [](const std::optional<eval::ErrorStatistics>& s, int decimals) {
    return s ? fixed(s->rmse, decimals) : std::string("n/a");
  };
  return {estimate_label(run, index), std::to_string(e.pairs.size()), fixed(e.alignment.scale, 6),
          fixed(e.ate.rmse, 6), fixed(e.ate.mean, 6), fixed(e.ate.median, 6), fixed(e.ate.std, 6),
          fixed(e.ate.min, 6), fixed(e.ate.max, 6), rpe(e.rpe_translation, 6), rpe(e.rpe_rotation_deg, 4),
          optional_fixed(e.kitti.t_rel, 4), optional_fixed(e.kitti.r_rel, 4)};
}

std::vector<Row> rows(const EvaluationRun& run) {
  std::vector<Row> result{header()};
  for (std::size_t i = 0; i < run.estimates.size(); ++i) result.push_back(row(run, i));
  return result;
}

}  // namespace

std::string estimate_label(const EvaluationRun& run, std::size_t index) {
  std::vector<std::filesystem::path> paths;
  for (const EstimateRun& estimate : run.estimates) paths.push_back(estimate.file.path);
  return estimate_labels(paths).at(index);
}

std::string text_table(const EvaluationRun& run) {
  const std::vector<Row> table = rows(run);
  std::vector<std::size_t> width(table.front().size(), 0);
  for (const Row& r : table)
    for (std::size_t c = 0; c < r.size(); ++c) width[c] = std::max(width[c], r[c].size());
  std::string text;
  for (const Row& r : table) {
    std::string line;
    for (std::size_t c = 0; c < r.size(); ++c) {
      const std::string pad(width[c] - r[c].size(), ' ');
      line += c == 0 ? r[c] + pad : "  " + pad + r[c];  // names left, numbers right
    }
    text += line + '\n';
  }
  return text;
}

std::string markdown_table(const EvaluationRun& run) {
  const std::vector<Row> table = rows(run);
  std::string text;
  for (std::size_t i = 0; i < table.size(); ++i) {
    std::string line = "|";
    for (const std::string& cell : table[i]) line += " " + cell + " |";
    text += line + '\n';
    if (i == 0) {
      std::string rule = "|---|";
      for (std::size_t c = 1; c < table[i].size(); ++c) rule += "---:|";
      text += rule + '\n';
    }
  }
  return text;
}

}  // namespace orbgpu::eval_tool
