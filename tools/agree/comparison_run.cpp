#include "comparison_run.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <optional>
#include <utility>

#include "common/progress_display.hpp"
#include "percent_text.hpp"

namespace orbgpu::agree {
namespace {

std::string size_text(cv::Size size) { return std::to_string(size.width) + "x" + std::to_string(size.height); }

// Compares the pair's matches when both sides have them, else records why not.
void compare_pair_matches(StereoComparison& stereo, const InputFrame& frame, const SideFrame& ref,
                          const SideFrame& cand, int max_mismatches) {
  const std::string name = frame.images.at(0).name;  // entries belong to the left keypoints
  if (!ref.matches || !cand.matches) {
    const std::string& problem = !ref.matches ? ref.matches_problem : cand.matches_problem;
    stereo.totals.skip(name, problem.empty() ? "no stereo matches" : problem);
    return;
  }
  stereo.totals.add(name, compare_stereo_matches(*ref.matches, *cand.matches, max_mismatches));
}

// "3/10 frames (3/5 pairs), exact 100.000%": counted in images, as the summary counts them.
std::string progress_text(std::size_t steps_done, std::optional<std::size_t> total, std::size_t images_per_step,
                          double exact_rate) {
  const std::size_t shown = total ? std::min(steps_done, *total) : steps_done;
  std::string text = std::to_string(shown * images_per_step);
  if (total) text += "/" + std::to_string(*total * images_per_step);
  text += " frames";
  if (images_per_step == 2)
    text += " (" + std::to_string(shown) + (total ? "/" + std::to_string(*total) : std::string()) + " pairs)";
  return text + ", exact " + percent_text(exact_rate);
}

}  // namespace

bool meets_requirement(const ComparisonRun& run, double percent) {
  if (run.accumulator.total().identical_row_rate() * 100.0 < percent) return false;
  return !run.stereo || run.stereo->totals.total().identical_rate() * 100.0 >= percent;
}

bool all_identical(const ComparisonRun& run) {
  return run.accumulator.total().identical() && (!run.stereo || run.stereo->totals.total().identical());
}

ComparisonRun run_comparison(FrameSource& source, FeatureSide& reference, FeatureSide& candidate,
                             const AgreeOptions& options, const StereoSetup& stereo) {
  ComparisonRun run{source.description(),
                    source.kind(),
                    reference.label(),
                    candidate.label(),
                    AgreementAccumulator(options.max_mismatches),
                    std::nullopt,
                    std::nullopt,
                    0,
                    0,
                    0,
                    std::nullopt,
                    stereo.not_compared};
  if (stereo.calibration)
    run.stereo = StereoComparison{*stereo.calibration, stereo.calibration_source,
                                  StereoAgreementTotals(options.max_mismatches)};
  using tools::ProgressDisplay;
  ProgressDisplay progress(ProgressDisplay::mode_for_stderr(!options.quiet), {});
  const std::optional<std::size_t> total_steps = source.frame_count();
  const std::size_t images_per_step = options.camera == CameraChoice::Both ? 2 : 1;
  const auto warn = [&](const std::string& message) {
    if (!options.quiet) std::cerr << progress.interrupt() << "orbgpu-agree: warning: " << message << '\n';
  };
  CompareOptions compare_options;
  compare_options.max_mismatches = options.max_mismatches;

  std::size_t frames_done = 0;
  while (std::optional<InputFrame> frame = source.next()) {
    const auto t0 = std::chrono::steady_clock::now();
    const SideFrame ref_frame = reference.features(*frame);
    const auto t1 = std::chrono::steady_clock::now();
    const SideFrame cand_frame = candidate.features(*frame);
    const auto t2 = std::chrono::steady_clock::now();
    run.reference_seconds += std::chrono::duration<double>(t1 - t0).count();
    run.candidate_seconds += std::chrono::duration<double>(t2 - t1).count();
    ++run.timed_frames;
    const std::vector<SideResult>& ref = ref_frame.images;
    const std::vector<SideResult>& cand = cand_frame.images;
    if (run.stereo && frame->images.size() == 2)
      compare_pair_matches(*run.stereo, *frame, ref_frame, cand_frame, options.max_mismatches);
    for (size_t i = 0; i < frame->images.size(); ++i) {
      const InputImage& image = frame->images[i];
      const std::string& problem = !image.problem.empty() ? image.problem
                                   : !ref[i].problem.empty() ? ref[i].problem
                                                             : cand[i].problem;
      if (!problem.empty()) {
        run.accumulator.skip(image.name, problem);
        warn("skipped " + image.name + ": " + problem);
        continue;
      }
      if (options.settings_image_size && image.gray.size() != *options.settings_image_size && !run.size_warning) {
        run.size_warning = "frame " + image.name + " is " + size_text(image.gray.size()) + ", but '" +
                           options.settings_path + "' gives Camera.width x Camera.height = " +
                           size_text(*options.settings_image_size);
        warn(*run.size_warning);
      }
      const FrameAgreement agreement = compare_features(*ref[i].features, *cand[i].features, compare_options);
      run.accumulator.add(image.name, agreement);
      if (!run.overlay || agreement.identical_row_rate() < run.overlay->identical_row_rate)
        run.overlay = OverlayFrame{image.name, image.gray, *ref[i].features, *cand[i].features,
                                   agreement.identical_row_rate()};
    }
    ++frames_done;
    progress.update(frames_done, total_steps, [&](ProgressDisplay::Mode mode, double) {
      const std::string text =
          progress_text(frames_done, total_steps, images_per_step, run.accumulator.total().identical_row_rate());
      return mode == ProgressDisplay::Mode::log ? "orbgpu-agree: " + text : text;
    });
  }
  progress.finish();
  return run;
}

}  // namespace orbgpu::agree
