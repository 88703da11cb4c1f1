#include "summary_table.hpp"

#include <cstdio>
#include <sstream>

#include "percent_text.hpp"
#include "stereo_text.hpp"

namespace orbgpu::agree {
namespace {

std::string padded(const std::string& text, size_t width) {
  return text.size() >= width ? text + " " : text + std::string(width - text.size(), ' ');
}

std::string row(const std::string& label, const std::string& value, const std::string& published = "") {
  if (published.empty()) return "  " + padded(label, 40) + value + "\n";
  return "  " + padded(label, 40) + padded(value, 18) + published + "\n";
}

}  // namespace

std::string summary_table(const ComparisonRun& run, const AgreeOptions& options) {
  const FrameAgreement& t = run.accumulator.total();
  std::ostringstream out;
  out << "orbgpu-agree: " << run.candidate_label << " (candidate) against " << run.reference_label
      << " (reference)\n";
  out << "  input: " << run.source_description << "\n";
  out << "  frames: " << run.accumulator.frames().size() << " compared, " << run.accumulator.skipped().size()
      << " skipped\n";
  if (run.timed_frames > 0) {
    const double n = static_cast<double>(run.timed_frames);
    char timing[160];
    std::snprintf(timing, sizeof timing, "  time per frame: %s %.3f ms, %s %.3f ms (wall clock)\n",
                  run.candidate_label.c_str(), 1e3 * run.candidate_seconds / n, run.reference_label.c_str(),
                  1e3 * run.reference_seconds / n);
    out << timing;
  }
  out << "\n";
  out << row("figure", "this run", "best published GPU port");
  out << row("keypoints (reference / candidate)",
             std::to_string(t.reference_count) + " / " + std::to_string(t.candidate_count));
  out << row("exact keypoints, same index", percent_text(t.exact_same_index_rate()));
  out << row("exact keypoints, set-matched", percent_text(t.exact_matched_rate()),
             percent_text(PublishedAgreement::exact_keypoints, 1));
  out << row("position (x, y, octave)", percent_text(t.position_rate()));
  out << row("descriptor bits equal", percent_text(t.bit_agreement(), 4),
             percent_text(PublishedAgreement::bit_agreement, 2));
  out << row("identical descriptors", percent_text(t.identical_descriptor_rate()),
             percent_text(PublishedAgreement::identical_descriptors, 1));
  out << row("exact agreement (identical rows)", percent_text(t.identical_row_rate()));
  out << row("mismatches", std::to_string(t.mismatch_count));
  if (run.stereo) {
    const StereoAgreement& s = run.stereo->totals.total();
    out << "\n  stereo matches: " << stereo_figures_text(s) << "\n";
    out << "  stereo pairs: " << run.stereo->totals.pairs().size() << " compared, "
        << run.stereo->totals.skipped().size() << " skipped; " << stereo_calibration_text(*run.stereo) << "\n";
  } else if (!run.stereo_not_compared.empty()) {
    out << "\n  stereo matches: not compared (" << run.stereo_not_compared << ")\n";
  }

  out << "\n  per octave     ref    cand   exact(set)   position   bits        identical desc\n";
  for (size_t o = 0; o < t.per_octave.size(); ++o) {
    const OctaveAgreement& a = t.per_octave[o];
    char line[160];
    std::snprintf(line, sizeof line, "  %-10zu %7d %7d   %-12s %-10s %-11s %s\n", o, a.reference_count,
                  a.candidate_count, percent_text(a.exact_matched_rate()).c_str(),
                  percent_text(a.position_rate()).c_str(), percent_text(a.bit_agreement(), 4).c_str(),
                  percent_text(a.identical_descriptor_rate()).c_str());
    out << line;
  }

  if (!t.mismatches.empty()) {
    out << "\n  first mismatches (kind frame ref-index cand-index: reference | candidate)\n";
    for (const KeypointMismatch& m : t.mismatches) {
      const auto keypoint = [](int index, const cv::KeyPoint& k) {
        if (index < 0) return std::string("-");
        char text[160];
        std::snprintf(text, sizeof text, "x=%.9g y=%.9g oct=%d angle=%.9g resp=%.9g size=%.9g", k.pt.x, k.pt.y,
                      k.octave, k.angle, k.response, k.size);
        return std::string(text);
      };
      out << "  " << to_string(m.kind) << " " << m.frame << " " << m.reference_index << " " << m.candidate_index
          << ": " << keypoint(m.reference_index, m.reference) << " | " << keypoint(m.candidate_index, m.candidate);
      if (m.hamming >= 0) out << " (hamming " << m.hamming << ")";
      out << "\n";
    }
  }
  if (run.stereo && !run.stereo->totals.total().mismatches.empty()) {
    out << "\n  first stereo mismatches (pair left-index: reference | candidate)\n";
    for (const StereoMismatch& m : run.stereo->totals.total().mismatches)
      out << "  " << m.frame << " " << m.index << ": " << stereo_entry_text(m.reference) << " | "
          << stereo_entry_text(m.candidate) << "\n";
  }
  if (!run.accumulator.skipped().empty()) {
    out << "\n  skipped frames\n";
    for (const SkippedFrame& s : run.accumulator.skipped()) out << "  " << s.name << ": " << s.reason << "\n";
  }
  if (run.stereo && !run.stereo->totals.skipped().empty()) {
    out << "\n  stereo pairs not compared\n";
    for (const SkippedStereoPair& s : run.stereo->totals.skipped()) out << "  " << s.name << ": " << s.reason << "\n";
  }
  out << "\n  result: " << (all_identical(run) ? "bit-identical" : "outputs differ");
  if (options.require_percent) {
    const bool met = meets_requirement(run, *options.require_percent);
    char required[32];
    std::snprintf(required, sizeof required, "%g%%", *options.require_percent);
    out << " (required " << required << ": " << (met ? "met" : "NOT met") << ")";
  }
  out << "\n";
  return out.str();
}

}  // namespace orbgpu::agree
