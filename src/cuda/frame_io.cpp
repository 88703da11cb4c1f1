#include "frame_io.hpp"

#include <cstring>
#include <stdexcept>
#include <string>

#include "../portable/portable_stages.hpp"
#include "orbgpu/arith/cell_grid.hpp"
#include "orbgpu/arith/stereo.hpp"

namespace orbgpu::cuda {

FrameParams frame_params(const std::vector<LappingArea>& laps, const StereoCalibration* calibration) {
  FrameParams p{};
  for (size_t i = 0; i < laps.size() && i < static_cast<size_t>(kMaxImages); ++i) {
    p.lap_begin[i] = laps[i].begin;
    p.lap_end[i] = laps[i].end;
  }
  if (calibration) {
    p.stereo_match = 1;
    p.stereo_bf = calibration->bf;
    p.stereo_max_d = arith::stereo_max_disparity(calibration->fx, calibration->bf);
  }
  return p;
}

void write_frame_input(const FramePlan& plan, const FrameParams& params, const std::vector<cv::Mat>& images,
                       std::uint8_t* upload) {
  std::memcpy(upload, &params, sizeof params);
  for (int i = 0; i < plan.images; ++i) {
    const DeviceLevel& d = plan.level(i, 0);
    const cv::Mat& m = images[static_cast<size_t>(i)];
    std::uint8_t* dst = upload + d.pixels;
    if (m.isContinuous()) {
      std::memcpy(dst, m.data, static_cast<size_t>(d.w) * d.h);
    } else {
      for (int y = 0; y < d.h; ++y) std::memcpy(dst + static_cast<size_t>(y) * d.w, m.ptr(y), d.w);
    }
  }
}

Features read_features(const FramePlan& plan, const std::uint8_t* output, int image) {
  const auto* h = reinterpret_cast<const OutHeader*>(output + plan.out_header[image]);
  if (h->pad[0] == kStereoBadInput)
    throw std::invalid_argument("orbgpu: stereo matching: a SAD window leaves its pyramid level");
  if (h->pad[0] != kNoError) {
    // Kernels check every capacity before they write; reaching one is an orbgpu bug.
    const char* what = h->pad[0] == kKeypointCapacity ? "the keypoints of a pyramid level"
                       : h->pad[0] == kCellCapacity   ? "the FAST survivors of a cell"
                       : h->pad[0] == kListCapacity   ? "the quadtree's node list"
                                                      : "an unknown buffer";
    const cv::Size size = plan.sizes[static_cast<size_t>(image)];
    throw std::runtime_error("orbgpu: internal error: " + std::string(what) + " of image " + std::to_string(image) +
                             " (" + std::to_string(size.width) + "x" + std::to_string(size.height) +
                             ") exceeded the planned capacity (code " + std::to_string(h->pad[0]) +
                             "); nothing was written past it. Please report this image.");
  }
  Features f;
  const int n = h->count;
  f.mono_count = h->mono;
  if (n == 0) return f;
  const auto* kps = reinterpret_cast<const OutKeypoint*>(output + plan.out_keypoints[image]);
  f.keypoints.reserve(n);
  for (int i = 0; i < n; ++i)
    f.keypoints.emplace_back(kps[i].x, kps[i].y, kps[i].size, kps[i].angle, kps[i].response, kps[i].octave, -1);
  f.descriptors.create(n, 32, CV_8U);
  std::memcpy(f.descriptors.data, output + plan.out_descriptors[image], static_cast<size_t>(n) * 32);
  return f;
}

StereoMatches read_matches(const FramePlan& plan, const std::uint8_t* output) {
  StereoMatches m;
  const int n = reinterpret_cast<const OutHeader*>(output + plan.out_header[0])->count;
  const auto* values = reinterpret_cast<const float*>(output + plan.out_stereo);
  m.u_right.assign(values, values + n);
  m.depth.assign(values + plan.stereo_capacity, values + plan.stereo_capacity + n);
  return m;
}

std::vector<cv::Mat> read_pyramid(const FramePlan& plan, int image, const std::vector<cv::Mat>& inputs,
                                  const std::uint8_t* image_arena) {
  if (image < 0 || image >= plan.images) throw std::out_of_range("orbgpu: no such image in the last frame");
  const cv::Mat& input = inputs.at(static_cast<size_t>(image));
  constexpr int pad = arith::kEdgeThreshold;
  std::vector<cv::Mat> levels(plan.nlevels);
  for (int l = 0; l < plan.nlevels; ++l) {
    const DeviceLevel& d = plan.level(image, l);
    cv::Mat padded(d.h + 2 * pad, d.w + 2 * pad, CV_8UC1);
    levels[l] = padded(cv::Rect(pad, pad, d.w, d.h));
    if (d.w == 0 || d.h == 0) continue;
    // The level's bytes in place (pitch w), copied into the padded image's interior.
    const cv::Mat pixels(d.h, d.w, CV_8UC1, const_cast<std::uint8_t*>(image_arena + d.pixels));
    pixels.copyTo(levels[l]);
    const bool use_input = l == 0 && !input.empty() && input.size() == levels[0].size();
    portable::make_border(use_input ? input : levels[l], padded, pad, l != 0 || !use_input);
  }
  return levels;
}

PipelineSnapshot read_snapshot(const FramePlan& plan, const DeviceFrame& frame, const std::uint8_t* base,
                               const ArenaReader& read) {
  PipelineSnapshot snap;
  // Copies `count` elements starting at `first` (a pointer into the arena at `base`).
  const auto read_array = [&](auto* destination, const auto* first, size_t count) {
    if (count > 0) read(destination, arena_offset(first, base), static_cast<long long>(count * sizeof(*destination)));
  };
  std::vector<int> counts(plan.levels.size()), cell_counts(plan.cells.size());
  read_array(counts.data(), frame.level_counts, counts.size());
  read_array(cell_counts.data(), frame.cell_counts, cell_counts.size());
  for (int l = 0; l < plan.nlevels; ++l) {
    const DeviceLevel& d = plan.level(0, l);
    cv::Mat scores(d.h, d.w, CV_16S);
    read_array(scores.ptr<std::int16_t>(), frame.scores + d.scores, static_cast<size_t>(d.w) * d.h);
    snap.scores.push_back(scores);
    int n = 0;
    for (int c = 0; c < d.n_cells; ++c) n += cell_counts[d.first_cell + c];
    std::vector<arith::Candidate> cands(n), kps(counts[l]);
    read_array(cands.data(), frame.candidates + d.candidates, cands.size());
    read_array(kps.data(), frame.keypoints + d.keypoints, kps.size());
    snap.candidates.push_back(std::move(cands));
    snap.keypoints.push_back(std::move(kps));
  }
  return snap;
}

}  // namespace orbgpu::cuda
