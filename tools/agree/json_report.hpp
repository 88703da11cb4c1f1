#pragma once
// --json: every figure, per frame and in total.
#include <string>

#include <nlohmann/json.hpp>

#include "agree_options.hpp"
#include "comparison_run.hpp"

namespace orbgpu::agree {

nlohmann::json agreement_json(const FrameAgreement& agreement);
nlohmann::json stereo_agreement_json(const StereoAgreement& agreement);
nlohmann::json run_json(const ComparisonRun& run, const AgreeOptions& options);
// Throws ToolError (usage) when the file cannot be written.
void write_json_report(const std::string& path, const ComparisonRun& run, const AgreeOptions& options);

}  // namespace orbgpu::agree
