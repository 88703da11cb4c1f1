#include "support/pipeline_stages.hpp"

#include <algorithm>
#include <string>

#include <gtest/gtest.h>

#include "orbgpu/arith/cell_grid.hpp"
#include "orbgpu/arith/fast.hpp"
#include "orbgpu/arith/octree.hpp"
#include "orbgpu/extractor.hpp"
#include "portable/portable_stages.hpp"

namespace orbgpu::test {
namespace {

std::vector<arith::Candidate> host_candidates(const cv::Mat& level, const ExtractorConfig& c) {
  std::vector<arith::Candidate> out, cell;
  const arith::CellGrid g = arith::make_cell_grid(level.cols, level.rows);
  if (!g.usable()) return out;
  for (int i = 0; i < g.rows; ++i)
    for (int j = 0; j < g.cols; ++j) {
      const arith::CellWindow w = arith::cell_window(g, i, j);
      if (w.skipped) continue;
      const cv::Mat win = level(cv::Range(w.y0, w.y1), cv::Range(w.x0, w.x1));
      portable::fast_window(win, c.ini_th_fast, cell);
      if (cell.empty()) portable::fast_window(win, c.min_th_fast, cell);
      for (arith::Candidate k : cell) {
        k.x += static_cast<float>(j * g.cell_w);
        k.y += static_cast<float>(i * g.cell_h);
        out.push_back(k);
      }
    }
  return out;
}

std::vector<arith::Candidate> host_kept(const std::vector<arith::Candidate>& cands, const cv::Mat& level, int target) {
  const arith::CellGrid g = arith::make_cell_grid(level.cols, level.rows);
  const int n = static_cast<int>(cands.size());
  if (n == 0) return {};
  const int n_ini = arith::octree_initial_nodes(g.max_x - g.min_x, g.max_y - g.min_y);
  std::vector<arith::OctreeNode> nodes(arith::octree_node_capacity(n, n_ini));
  std::vector<int> free_nodes(nodes.size()), keys(n), scratch(n), selected(n);
  std::vector<arith::OctreeExpansion> e(arith::octree_expansion_capacity(n)), p(e.size());
  const int kept = arith::distribute_octree(cands.data(), n, g.min_x, g.max_x, g.min_y, g.max_y, target,
                                            {nodes.data(), free_nodes.data(), keys.data(), scratch.data(), e.data(), p.data()},
                                            selected.data());
  std::vector<arith::Candidate> out;
  for (int k = 0; k < kept; ++k) {
    arith::Candidate c = cands[selected[k]];
    c.x += 16;
    c.y += 16;
    out.push_back(c);
  }
  return out;
}

std::string first_candidate_difference(const std::vector<arith::Candidate>& a, const std::vector<arith::Candidate>& b) {
  for (size_t i = 0; i < std::min(a.size(), b.size()); ++i)
    if (a[i].x != b[i].x || a[i].y != b[i].y || a[i].response != b[i].response)
      return "entry " + std::to_string(i) + ": host (" + std::to_string(a[i].x) + "," + std::to_string(a[i].y) + "," +
             std::to_string(a[i].response) + ") pipeline (" + std::to_string(b[i].x) + "," + std::to_string(b[i].y) + "," +
             std::to_string(b[i].response) + ")";
  if (a.size() != b.size()) return "host has " + std::to_string(a.size()) + " entries, pipeline " + std::to_string(b.size());
  return "";
}

}  // namespace

void expect_stages_match_host(const cv::Mat& img, const ExtractorConfig& config, const std::vector<cv::Mat>& gpu_levels,
                              const PipelineSnapshot& snap) {
  Extractor ref(config, Backend::Reference);
  ref.extract(img);
  const std::vector<cv::Mat> levels = ref.pyramid();
  ASSERT_EQ(gpu_levels.size(), levels.size());
  ASSERT_EQ(snap.scores.size(), levels.size());
  for (size_t l = 0; l < levels.size(); ++l) {
    const cv::Mat& level = levels[l];
    ASSERT_EQ(cv::norm(level, gpu_levels[l], cv::NORM_INF), 0.0) << "pyramid level " << l;
    // The padding around each level (mvImagePyramid's border) too.
    cv::Mat padded_ref = level, padded = gpu_levels[l];
    const int pad = arith::kEdgeThreshold;
    padded_ref.adjustROI(pad, pad, pad, pad);
    padded.adjustROI(pad, pad, pad, pad);
    ASSERT_EQ(padded.size(), padded_ref.size()) << "padded pyramid level " << l;
    ASSERT_EQ(cv::norm(padded_ref, padded, cv::NORM_INF), 0.0) << "border of pyramid level " << l;
    // The pipeline keeps scores only where they can decide: screened at the lower threshold.
    const int screen = std::min(arith::fast_clamp_threshold(config.ini_th_fast),
                                arith::fast_clamp_threshold(config.min_th_fast));
    int score_mismatches = 0;
    std::string first;
    for (int y = 3; y < level.rows - 3; ++y)
      for (int x = 3; x < level.cols - 3; ++x) {
        const int h = arith::fast_screened_score(level.ptr(y) + x, static_cast<int>(level.step), screen);
        const int d = snap.scores[l].at<std::int16_t>(y, x);
        if (h != d && score_mismatches++ == 0)
          first = "(" + std::to_string(x) + "," + std::to_string(y) + ") host " + std::to_string(h) + " pipeline " + std::to_string(d);
      }
    ASSERT_EQ(score_mismatches, 0) << "FAST scores of level " << l << ", first at " << first;
    const std::vector<arith::Candidate> cands = host_candidates(level, config);
    ASSERT_EQ(first_candidate_difference(cands, snap.candidates[l]), "") << "candidates of level " << l;
    const std::vector<arith::Candidate> kept = host_kept(cands, level, ref.scales().features_per_level[l]);
    ASSERT_EQ(first_candidate_difference(kept, snap.keypoints[l]), "") << "quadtree output of level " << l;
  }
}

}  // namespace orbgpu::test
