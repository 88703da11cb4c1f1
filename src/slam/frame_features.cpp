#include "orbgpu/slam/frame_features.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace orbgpu::slam {

FeatureGrid::FeatureGrid(const std::vector<cv::KeyPoint>& keys, int width, int height)
    : inv_cell_w_(kCols / static_cast<double>(width)), inv_cell_h_(kRows / static_cast<double>(height)),
      cells_(static_cast<std::size_t>(kCols * kRows)) {
  for (std::size_t i = 0; i < keys.size(); ++i) {
    const int cx = static_cast<int>(std::lround(keys[i].pt.x * inv_cell_w_));
    const int cy = static_cast<int>(std::lround(keys[i].pt.y * inv_cell_h_));
    if (cx < 0 || cx >= kCols || cy < 0 || cy >= kRows) continue;
    cells_[static_cast<std::size_t>(cy * kCols + cx)].push_back(static_cast<int>(i));
  }
}

std::vector<int> FeatureGrid::in_area(const std::vector<cv::KeyPoint>& keys, double x, double y, double r,
                                      int min_level, int max_level) const {
  std::vector<int> out;
  if (cells_.empty()) return out;
  const int x0 = std::max(0, static_cast<int>(std::floor((x - r) * inv_cell_w_)));
  const int x1 = std::min(kCols - 1, static_cast<int>(std::ceil((x + r) * inv_cell_w_)));
  const int y0 = std::max(0, static_cast<int>(std::floor((y - r) * inv_cell_h_)));
  const int y1 = std::min(kRows - 1, static_cast<int>(std::ceil((y + r) * inv_cell_h_)));
  if (x0 > x1 || y0 > y1) return out;
  for (int cx = x0; cx <= x1; ++cx) {
    for (int cy = y0; cy <= y1; ++cy) {
      for (const int i : cells_[static_cast<std::size_t>(cy * kCols + cx)]) {
        const cv::KeyPoint& k = keys[static_cast<std::size_t>(i)];
        if (k.octave < min_level || (max_level >= 0 && k.octave > max_level)) continue;
        if (std::abs(k.pt.x - x) < r && std::abs(k.pt.y - y) < r) out.push_back(i);
      }
    }
  }
  return out;
}

std::shared_ptr<const FrameFeatures> FrameFeatures::from_stereo(StereoFeatures features, const StereoCamera& camera) {
  auto out = std::make_shared<FrameFeatures>();
  const std::size_t n = features.left.keypoints.size();
  if (static_cast<std::size_t>(features.left.descriptors.rows) != n && n > 0)
    throw std::invalid_argument("frame features: descriptor rows differ from keypoint count");
  if (features.matches.u_right.size() != n || features.matches.depth.size() != n)
    throw std::invalid_argument("frame features: stereo matches missing (extract with a StereoCalibration)");
  out->keys = std::move(features.left.keypoints);
  out->descriptors = features.left.descriptors;
  out->u_right = std::move(features.matches.u_right);
  out->depth = std::move(features.matches.depth);
  out->grid = FeatureGrid(out->keys, camera.width, camera.height);
  return out;
}

}  // namespace orbgpu::slam
