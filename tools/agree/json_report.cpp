#include "json_report.hpp"

#include <fstream>

#include "tool_error.hpp"

namespace orbgpu::agree {
namespace {

using nlohmann::json;

json keypoint_json(const cv::KeyPoint& k) {
  return {{"x", k.pt.x}, {"y", k.pt.y}, {"octave", k.octave}, {"angle", k.angle},
          {"response", k.response}, {"size", k.size}};
}

json mismatch_json(const KeypointMismatch& m) {
  json j = {{"kind", to_string(m.kind)}, {"reference_index", m.reference_index},
            {"candidate_index", m.candidate_index}};
  if (!m.frame.empty()) j["frame"] = m.frame;
  j["reference"] = m.reference_index >= 0 ? keypoint_json(m.reference) : json(nullptr);
  j["candidate"] = m.candidate_index >= 0 ? keypoint_json(m.candidate) : json(nullptr);
  j["hamming"] = m.hamming >= 0 ? json(m.hamming) : json(nullptr);
  return j;
}

json octave_json(int octave, const OctaveAgreement& o) {
  return {{"octave", octave},
          {"reference_count", o.reference_count},
          {"candidate_count", o.candidate_count},
          {"exact_matched", o.exact_matched},
          {"position_matched", o.position_matched},
          {"identical_descriptors", o.identical_descriptors},
          {"equal_bits", o.equal_bits},
          {"exact_matched_rate", o.exact_matched_rate()},
          {"position_rate", o.position_rate()},
          {"bit_agreement", o.bit_agreement()},
          {"identical_descriptor_rate", o.identical_descriptor_rate()}};
}

json config_json(const AgreeOptions& o) {
  return {{"nfeatures", o.config.nfeatures},
          {"scale_factor", o.config.scale_factor},
          {"nlevels", o.config.nlevels},
          {"ini_th_fast", o.config.ini_th_fast},
          {"min_th_fast", o.config.min_th_fast},
          {"descriptor_rounding", o.config.rounding == DescriptorRounding::Fused ? "fused" : "separate"},
          {"lapping", {o.lapping.begin, o.lapping.end}},
          {"settings", o.settings_path.empty() ? json(nullptr) : json(o.settings_path)}};
}

json stereo_entry_json(const std::optional<StereoEntry>& e) {
  if (!e) return nullptr;
  return {{"u_right", e->u_right}, {"depth", e->depth}};
}

json stereo_run_json(const ComparisonRun& run) {
  if (!run.stereo) return {{"compared", false}, {"reason", run.stereo_not_compared}};
  const StereoComparison& s = *run.stereo;
  json pairs = json::array();
  for (const StereoPairRecord& r : s.totals.pairs()) {
    json p = stereo_agreement_json(r.agreement);
    p["name"] = r.name;
    pairs.push_back(p);
  }
  json skipped = json::array();
  for (const SkippedStereoPair& p : s.totals.skipped()) skipped.push_back({{"name", p.name}, {"reason", p.reason}});
  return {{"compared", true},
          {"calibration", {{"fx", s.calibration.fx}, {"bf", s.calibration.bf}, {"source", s.calibration_source}}},
          {"pairs_compared", s.totals.pairs().size()},
          {"pairs_skipped", s.totals.skipped().size()},
          {"total", stereo_agreement_json(s.totals.total())},
          {"pairs", pairs},
          {"skipped", skipped}};
}

}  // namespace

json stereo_agreement_json(const StereoAgreement& a) {
  json mismatches = json::array();
  for (const StereoMismatch& m : a.mismatches) {
    json j = {{"index", m.index}, {"reference", stereo_entry_json(m.reference)},
              {"candidate", stereo_entry_json(m.candidate)}};
    if (!m.frame.empty()) j["frame"] = m.frame;
    mismatches.push_back(j);
  }
  return {{"reference_count", a.reference_count},
          {"candidate_count", a.candidate_count},
          {"compared", a.compared},
          {"identical_entries", a.identical_entries},
          {"reference_matched", a.reference_matched},
          {"candidate_matched", a.candidate_matched},
          {"both_matched", a.both_matched},
          {"identical_rate", a.identical_rate()},
          {"identical", a.identical()},
          {"mismatch_count", a.mismatch_count},
          {"mismatches", mismatches}};
}

json agreement_json(const FrameAgreement& a) {
  json j = {{"reference_count", a.reference_count},
            {"candidate_count", a.candidate_count},
            {"rows", a.rows},
            {"reference_mono_count", a.reference_mono_count},
            {"candidate_mono_count", a.candidate_mono_count},
            {"exact_same_index", a.exact_same_index},
            {"exact_matched", a.exact_matched},
            {"position_matched", a.position_matched},
            {"identical_descriptors", a.identical_descriptors},
            {"identical_rows", a.identical_rows},
            {"equal_bits", a.equal_bits},
            {"exact_same_index_rate", a.exact_same_index_rate()},
            {"exact_matched_rate", a.exact_matched_rate()},
            {"position_rate", a.position_rate()},
            {"bit_agreement", a.bit_agreement()},
            {"identical_descriptor_rate", a.identical_descriptor_rate()},
            {"identical_row_rate", a.identical_row_rate()},
            {"identical", a.identical()},
            {"hamming_histogram", a.hamming_histogram},
            {"mismatch_count", a.mismatch_count}};
  json octaves = json::array();
  for (size_t o = 0; o < a.per_octave.size(); ++o) octaves.push_back(octave_json(static_cast<int>(o), a.per_octave[o]));
  j["per_octave"] = octaves;
  json mismatches = json::array();
  for (const KeypointMismatch& m : a.mismatches) mismatches.push_back(mismatch_json(m));
  j["mismatches"] = mismatches;
  return j;
}

json run_json(const ComparisonRun& run, const AgreeOptions& options) {
  json frames = json::array();
  for (const FrameRecord& r : run.accumulator.frames()) {
    json f = agreement_json(r.agreement);
    f["name"] = r.name;
    frames.push_back(f);
  }
  json skipped = json::array();
  for (const SkippedFrame& s : run.accumulator.skipped()) skipped.push_back({{"name", s.name}, {"reason", s.reason}});
  const FrameAgreement& total = run.accumulator.total();
  json j = {{"tool", "orbgpu-agree"},
            {"input", {{"path", options.input}, {"kind", run.source_kind}, {"description", run.source_description}}},
            {"reference", run.reference_label},
            {"candidate", run.candidate_label},
            {"config", config_json(options)},
            {"published", {{"exact_keypoints", PublishedAgreement::exact_keypoints},
                           {"bit_agreement", PublishedAgreement::bit_agreement},
                           {"identical_descriptors", PublishedAgreement::identical_descriptors}}},
            {"frames_compared", run.accumulator.frames().size()},
            {"frames_skipped", run.accumulator.skipped().size()},
            {"seconds", {{"reference", run.reference_seconds}, {"candidate", run.candidate_seconds},
                         {"frames", run.timed_frames}}},
            {"total", agreement_json(total)},
            {"frames", frames},
            {"skipped", skipped}};
  if (options.camera_given || run.source_kind == "euroc") j["input"]["camera"] = to_string(options.camera);
  if (run.stereo || !run.stereo_not_compared.empty()) j["stereo"] = stereo_run_json(run);
  if (run.size_warning) j["warnings"] = json::array({*run.size_warning});
  if (options.require_percent) {
    j["require_percent"] = *options.require_percent;
    j["passed"] = meets_requirement(run, *options.require_percent);
  }
  return j;
}

void write_json_report(const std::string& path, const ComparisonRun& run, const AgreeOptions& options) {
  std::ofstream out(path);
  if (!out) usage_error("cannot write the JSON report '" + path + "'");
  out << run_json(run, options).dump(2) << '\n';
  if (!out) usage_error("error writing the JSON report '" + path + "'");
}

}  // namespace orbgpu::agree
