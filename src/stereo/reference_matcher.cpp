// The Reference matcher: ORB-SLAM3's own formulation (docs/algorithm.md S.3) with its data
// structures and OpenCV calls: row lists, cv::norm for the Hamming distance and the L1 window
// distance, a sort of (SAD, index) pairs for the median. Its float expressions are written as
// the reference writes them; the project compiles without FMA contraction.
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "stereo_inputs.hpp"

namespace orbgpu::stereo {
namespace {

constexpr int kThHigh = 100;
constexpr int kThLow = 50;
constexpr int kHalfWindow = 5;
constexpr int kSearch = 5;

std::vector<std::vector<int>> row_lists(const StereoInputs& in) {
  std::vector<std::vector<int>> rows(static_cast<size_t>(in.rows));
  for (size_t j = 0; j < in.right.size(); ++j) {
    const arith::StereoPoint& k = in.right[j];
    const float r = 2.0f * in.params.scale[k.octave];
    const int top = static_cast<int>(std::floor(k.y - r));
    const int bottom = static_cast<int>(std::ceil(k.y + r));
    // Rows outside the image are undefined behaviour in ORB-SLAM3; no keypoint reaches them.
    for (int y = std::max(top, 0); y <= std::min(bottom, in.rows - 1); ++y)
      rows[static_cast<size_t>(y)].push_back(static_cast<int>(j));
  }
  return rows;
}

cv::Mat descriptor_row(const std::vector<std::uint32_t>& words, size_t i) {
  return cv::Mat(1, 32, CV_8U, const_cast<std::uint32_t*>(&words[i * 8]));
}

}  // namespace

void match_reference(const StereoInputs& in, StereoMatches& out) {
  const int th_orb = (kThHigh + kThLow) / 2;
  // mb is read uninitialised by ORB-SLAM3 at this point; orbgpu uses the value the Frame stores
  // right after matching (docs/algorithm.md S.2.5).
  const float mb = in.params.bf / in.fx;
  const float min_z = mb;
  const float min_d = 0.0f;
  const float max_d = in.params.bf / min_z;
  const std::vector<std::vector<int>> rows = row_lists(in);
  std::vector<std::pair<int, int>> dist_index;

  for (size_t i = 0; i < in.left.size(); ++i) {
    const arith::StereoPoint& kl = in.left[i];
    const int level_l = kl.octave;
    const float vl = kl.y, ul = kl.x;
    const std::vector<int>& candidates = rows[static_cast<size_t>(static_cast<unsigned>(vl))];
    if (candidates.empty()) continue;
    const float min_u = ul - max_d;
    const float max_u = ul - min_d;
    if (max_u < 0) continue;

    int best_dist = kThHigh;
    int best_idx = -1;
    const cv::Mat dl = descriptor_row(in.left_desc, i);
    for (int j : candidates) {
      const arith::StereoPoint& kr = in.right[static_cast<size_t>(j)];
      if (kr.octave < level_l - 1 || kr.octave > level_l + 1) continue;
      const float ur = kr.x;
      if (ur >= min_u && ur <= max_u) {
        const int dist = static_cast<int>(
            cv::norm(dl, descriptor_row(in.right_desc, static_cast<size_t>(j)), cv::NORM_HAMMING));
        if (dist < best_dist) {
          best_dist = dist;
          best_idx = j;
        }
      }
    }
    if (best_dist >= th_orb) continue;

    const float ur0 = in.right[static_cast<size_t>(best_idx)].x;
    const float inv = in.params.inv_scale[level_l];
    const float scaled_ul = std::round(ul * inv);
    const float scaled_vl = std::round(vl * inv);
    const float scaled_ur0 = std::round(ur0 * inv);
    const cv::Mat& pl = (*in.left_levels)[static_cast<size_t>(level_l)];
    const cv::Mat& pr = (*in.right_levels)[static_cast<size_t>(level_l)];

    const float ini_u = scaled_ur0 + kSearch - kHalfWindow;
    const float end_u = scaled_ur0 + kSearch + kHalfWindow + 1;
    if (ini_u < 0 || end_u >= pr.cols) continue;
    const int xl = static_cast<int>(scaled_ul), yl = static_cast<int>(scaled_vl);
    const int x0 = static_cast<int>(scaled_ur0);
    if (x0 < kHalfWindow + kSearch || xl < kHalfWindow || xl + kHalfWindow >= pl.cols ||
        yl < kHalfWindow || yl + kHalfWindow >= pl.rows)
      throw std::invalid_argument("orbgpu: match_stereo: the SAD windows of left keypoint " +
                                  std::to_string(i) + " leave pyramid level " +
                                  std::to_string(level_l) + " (not extractor output)");

    const cv::Mat il = pl.rowRange(yl - kHalfWindow, yl + kHalfWindow + 1)
                           .colRange(xl - kHalfWindow, xl + kHalfWindow + 1);
    int best_sad = INT_MAX;
    int best_inc = 0;
    std::vector<float> dists(2 * kSearch + 1);
    for (int inc = -kSearch; inc <= kSearch; ++inc) {
      const cv::Mat ir = pr.rowRange(yl - kHalfWindow, yl + kHalfWindow + 1)
                             .colRange(x0 + inc - kHalfWindow, x0 + inc + kHalfWindow + 1);
      const float dist = static_cast<float>(cv::norm(il, ir, cv::NORM_L1));
      if (dist < best_sad) {
        best_sad = static_cast<int>(dist);
        best_inc = inc;
      }
      dists[static_cast<size_t>(kSearch + inc)] = dist;
    }
    if (best_inc == -kSearch || best_inc == kSearch) continue;

    const float dist1 = dists[static_cast<size_t>(kSearch + best_inc - 1)];
    const float dist2 = dists[static_cast<size_t>(kSearch + best_inc)];
    const float dist3 = dists[static_cast<size_t>(kSearch + best_inc + 1)];
    const float delta_r = (dist1 - dist3) / (2.0f * (dist1 + dist3 - 2.0f * dist2));
    if (delta_r < -1 || delta_r > 1) continue;

    float best_ur = in.params.scale[level_l] *
                    (scaled_ur0 + static_cast<float>(best_inc) + delta_r);
    float disparity = ul - best_ur;
    if (disparity >= min_d && disparity < max_d) {
      if (disparity <= 0) {
        disparity = 0.01f;
        best_ur = static_cast<float>(ul - 0.01);
      }
      out.depth[i] = in.params.bf / disparity;
      out.u_right[i] = best_ur;
      dist_index.emplace_back(best_sad, static_cast<int>(i));
    }
  }

  if (dist_index.empty()) return;  // ORB-SLAM3 reads past an empty list here
  std::sort(dist_index.begin(), dist_index.end());
  const float median = static_cast<float>(dist_index[dist_index.size() / 2].first);
  const float th_dist = 1.5f * 1.4f * median;
  for (size_t k = dist_index.size(); k-- > 0;) {
    if (static_cast<float>(dist_index[k].first) < th_dist) break;
    out.u_right[static_cast<size_t>(dist_index[k].second)] = -1.0f;
    out.depth[static_cast<size_t>(dist_index[k].second)] = -1.0f;
  }
}

}  // namespace orbgpu::stereo
