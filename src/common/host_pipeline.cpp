#include "host_pipeline.hpp"

#include <chrono>
#include <optional>
#include <stdexcept>

#include "orbgpu/arith/brief.hpp"
#include "orbgpu/arith/brief_pattern.hpp"
#include "orbgpu/arith/cell_grid.hpp"
#include "orbgpu/arith/hd.hpp"
#include "orbgpu/arith/lapping.hpp"
#include "orbgpu/arith/orientation.hpp"

namespace orbgpu {
namespace {

constexpr int kPad = arith::kEdgeThreshold;

arith::OffsetRounding to_arith(DescriptorRounding r) {
  return r == DescriptorRounding::Fused ? arith::OffsetRounding::Fused
                                        : arith::OffsetRounding::Separate;
}

// Runs `stage` and, with non-null times, stores its duration in `part`; without times it does
// not read the clock.
template <class Stage>
auto run_timed(ExtractionTimes* times, std::optional<double> ExtractionTimes::*part, Stage&& stage) {
  using Clock = std::chrono::steady_clock;
  if (!times) return stage();
  const auto start = Clock::now();
  auto result = stage();
  times->*part = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
  return result;
}

}  // namespace

HostPipeline::HostPipeline(const ExtractorConfig& config,
                           std::unique_ptr<StagePrimitives> primitives, StereoMatcher matcher)
    : config_(config),
      scales_(ScaleTables::compute(config)),
      prim_(std::move(primitives)),
      matcher_(matcher) {}

std::vector<cv::Mat> HostPipeline::pyramid() const {
  const ExclusiveUse::Scope in_use(in_use_);
  return levels_;
}

std::vector<cv::Mat> HostPipeline::stereo_pyramid(int image) const {
  const ExclusiveUse::Scope in_use(in_use_);
  if (image == 0) return levels_;
  if (image == 1) return right_levels_;
  throw std::out_of_range("orbgpu: a stereo pair has images 0 (left) and 1 (right)");
}

Features HostPipeline::extract(const cv::Mat& gray, LappingArea lapping) {
  const ExclusiveUse::Scope in_use(in_use_);
  return extract_one(gray, lapping);
}

StereoFeatures HostPipeline::extract_stereo(const cv::Mat& left, const cv::Mat& right,
                                            LappingArea left_lapping, LappingArea right_lapping,
                                            ExtractionTimes* times) {
  const ExclusiveUse::Scope in_use(in_use_);
  return extract_pair(left, right, left_lapping, right_lapping, times);
}

StereoFeatures HostPipeline::extract_pair(const cv::Mat& left, const cv::Mat& right,
                                          LappingArea left_lapping, LappingArea right_lapping,
                                          ExtractionTimes* times) {
  StereoFeatures out;
  out.right = run_timed(times, &ExtractionTimes::right_ms, [&] { return extract_one(right, right_lapping); });
  padded_.swap(right_padded_);
  levels_.swap(right_levels_);
  // Last, so pyramid() shows the left image.
  out.left = run_timed(times, &ExtractionTimes::left_ms, [&] { return extract_one(left, left_lapping); });
  return out;
}

StereoFeatures HostPipeline::extract_stereo(const cv::Mat& left, const cv::Mat& right,
                                            const StereoCalibration& calibration,
                                            ExtractionTimes* times) {
  const ExclusiveUse::Scope in_use(in_use_);
  StereoFeatures out = extract_pair(left, right, LappingArea{0, 0}, LappingArea{0, 0}, times);
  out.matches = run_timed(times, &ExtractionTimes::stereo_matching_ms, [&] {
    return match_stereo(out.left, out.right, levels_, right_levels_, scales_, calibration, matcher_);
  });
  return out;
}

void HostPipeline::build_pyramid(const cv::Mat& image) {
  const ScopedStageTime timed(times_, &HostStageTimes::pyramid);
  const int n = scales_.levels();
  padded_.resize(n);
  levels_.resize(n);
  for (int l = 0; l < n; ++l) {
    const cv::Size sz = scales_.level_size(image.size(), l);
    padded_[l].create(sz.height + 2 * kPad, sz.width + 2 * kPad, CV_8UC1);
    levels_[l] = padded_[l](cv::Rect(kPad, kPad, sz.width, sz.height));
    if (l == 0) {
      image.copyTo(levels_[0]);
      prim_->make_border(image, padded_[0], false);
    } else if (sz.area() == 0) {
      // Levels that round to no pixels (tiny images, many levels) hold nothing; ORB-SLAM3's
      // cv::resize would throw here.
      padded_[l].setTo(0);
    } else {
      prim_->downscale(levels_[l - 1], levels_[l]);
      prim_->make_border(levels_[l], padded_[l], true);
    }
  }
}

std::vector<cv::KeyPoint> HostPipeline::detect_and_distribute(int level) const {
  const cv::Mat& img = levels_[level];
  const arith::CellGrid grid = arith::make_cell_grid(img.cols, img.rows);
  if (!grid.usable()) return {};

  // Candidates in ORB-SLAM3's order: cells row-major, FAST's order inside a cell.
  std::vector<arith::Candidate> candidates;
  std::vector<arith::Candidate> cell;
  std::optional<ScopedStageTime> timed(std::in_place, times_, &HostStageTimes::fast);
  for (int i = 0; i < grid.rows; ++i) {
    for (int j = 0; j < grid.cols; ++j) {
      const arith::CellWindow w = arith::cell_window(grid, i, j);
      if (w.skipped) continue;
      const cv::Mat window = img(cv::Range(w.y0, w.y1), cv::Range(w.x0, w.x1));
      prim_->fast(window, config_.ini_th_fast, cell);
      // The fallback threshold is decided per cell, on an empty first pass.
      if (cell.empty()) prim_->fast(window, config_.min_th_fast, cell);
      for (arith::Candidate c : cell) {
        c.x += static_cast<float>(j * grid.cell_w);
        c.y += static_cast<float>(i * grid.cell_h);
        candidates.push_back(c);
      }
    }
  }

  timed.emplace(times_, &HostStageTimes::octree);
  const int n = static_cast<int>(candidates.size());
  const int n_ini = arith::octree_initial_nodes(grid.max_x - grid.min_x, grid.max_y - grid.min_y);
  std::vector<arith::OctreeNode> nodes(arith::octree_node_capacity(n, n_ini));
  std::vector<int> free_nodes(nodes.size()), keys(n), scratch(n), selected(n);
  std::vector<arith::OctreeExpansion> expand(arith::octree_expansion_capacity(n));
  std::vector<arith::OctreeExpansion> pending(expand.size());
  const arith::OctreeWorkspace ws{nodes.data(),  free_nodes.data(), keys.data(),
                                  scratch.data(), expand.data(),     pending.data()};
  const int kept = arith::distribute_octree(candidates.data(), n, grid.min_x, grid.max_x,
                                            grid.min_y, grid.max_y,
                                            scales_.features_per_level[level], ws, selected.data());

  timed.emplace(times_, &HostStageTimes::orientation);
  std::vector<cv::KeyPoint> keypoints;
  keypoints.reserve(kept);
  const float size = static_cast<float>(scales_.patch_sizes[level]);
  for (int k = 0; k < kept; ++k) {
    const arith::Candidate& c = candidates[selected[k]];
    const float x = c.x + static_cast<float>(grid.min_x);
    const float y = c.y + static_cast<float>(grid.min_y);
    const std::uint8_t* centre = img.ptr<std::uint8_t>(arith::round_even(y)) + arith::round_even(x);
    const arith::Moments m = arith::intensity_moments(centre, static_cast<int>(img.step));
    const float angle = prim_->fast_atan2(static_cast<float>(m.m01), static_cast<float>(m.m10));
    keypoints.emplace_back(x, y, size, angle, c.response, level, -1);
  }
  return keypoints;
}

void HostPipeline::compute_descriptors(int level, const std::vector<cv::KeyPoint>& keypoints,
                                       cv::Mat& descriptors) const {
  std::optional<ScopedStageTime> timed(std::in_place, times_, &HostStageTimes::blur);
  const cv::Mat standalone = levels_[level].clone();
  cv::Mat blurred;
  prim_->gaussian_blur(standalone, blurred);
  timed.emplace(times_, &HostStageTimes::descriptors);
  descriptors.create(static_cast<int>(keypoints.size()), arith::kDescriptorBytes, CV_8U);
  const arith::OffsetRounding rounding = to_arith(config_.rounding);
  for (size_t i = 0; i < keypoints.size(); ++i) {
    const cv::KeyPoint& k = keypoints[i];
    const arith::SinCos sc = prim_->sincos(arith::degrees_to_radians(k.angle));
    const std::uint8_t* centre = blurred.ptr<std::uint8_t>(arith::round_even(k.pt.y)) +
                                 arith::round_even(k.pt.x);
    arith::brief_descriptor(centre, static_cast<int>(blurred.step), sc.cos, sc.sin,
                            arith::kBriefPattern, rounding,
                            descriptors.ptr<std::uint8_t>(static_cast<int>(i)));
  }
}

Features HostPipeline::extract_one(const cv::Mat& gray, LappingArea lapping) {
  build_pyramid(gray);
  const int n_levels = scales_.levels();
  std::vector<std::vector<cv::KeyPoint>> per_level(n_levels);
  int n = 0;
  for (int l = 0; l < n_levels; ++l) {
    per_level[l] = detect_and_distribute(l);
    n += static_cast<int>(per_level[l].size());
  }

  Features out;
  if (n == 0) return out;
  out.keypoints.resize(n);
  out.descriptors.create(n, arith::kDescriptorBytes, CV_8U);
  int mono = 0, lap = 0;
  for (int l = 0; l < n_levels; ++l) {
    if (per_level[l].empty()) continue;
    cv::Mat desc;
    compute_descriptors(l, per_level[l], desc);
    const ScopedStageTime timed(times_, &HostStageTimes::assembly);
    const float scale = scales_.scale_factors[l];
    for (size_t i = 0; i < per_level[l].size(); ++i) {
      cv::KeyPoint k = per_level[l][i];
      k.pt.x = arith::to_level0(k.pt.x, scale, l);
      k.pt.y = arith::to_level0(k.pt.y, scale, l);
      const bool in_area = arith::in_lapping_area(k.pt.x, lapping.begin, lapping.end);
      const int slot = arith::output_slot(in_area, mono, lap, n);
      (in_area ? lap : mono) += 1;
      out.keypoints[slot] = k;
      desc.row(static_cast<int>(i)).copyTo(out.descriptors.row(slot));
    }
  }
  out.mono_count = mono;
  return out;
}

}  // namespace orbgpu
