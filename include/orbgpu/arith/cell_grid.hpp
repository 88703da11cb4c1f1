#pragma once
// The per-level grid of FAST cells (algorithm 3.3): ~35-pixel cells over the detection area
// [16, w-16) x [16, h-16), each scanned through a window 6 pixels larger than the cell.
#include "orbgpu/arith/fast.hpp"
#include "orbgpu/arith/hd.hpp"

namespace orbgpu::arith {

inline constexpr int kEdgeThreshold = 19;
inline constexpr int kDetectionBorder = kEdgeThreshold - 3;  // minX = minY = 16
inline constexpr float kCellSize = 35.f;
inline constexpr int kCellOverlap = 6;

struct CellGrid {
  int min_x, min_y, max_x, max_y;  // detection area [min, max)
  int cols, rows;                  // number of cells
  int cell_w, cell_h;              // cell pitch
  // ORB-SLAM3 divides by zero when a level is narrower or lower than one cell (its
  // precondition, algorithm 3.3); orbgpu defines such a level to contribute no keypoints.
  ORBGPU_HD bool usable() const { return cols >= 1 && rows >= 1; }
};

ORBGPU_HD inline CellGrid make_cell_grid(int level_w, int level_h) {
  CellGrid g{};
  g.min_x = g.min_y = kDetectionBorder;
  g.max_x = level_w - kDetectionBorder;
  g.max_y = level_h - kDetectionBorder;
  const float width = static_cast<float>(g.max_x - g.min_x);
  const float height = static_cast<float>(g.max_y - g.min_y);
  g.cols = width > 0.f ? static_cast<int>(fdiv(width, kCellSize)) : 0;
  g.rows = height > 0.f ? static_cast<int>(fdiv(height, kCellSize)) : 0;
  if (g.usable()) {
    g.cell_w = static_cast<int>(ceilf(fdiv(width, static_cast<float>(g.cols))));
    g.cell_h = static_cast<int>(ceilf(fdiv(height, static_cast<float>(g.rows))));
  }
  return g;
}

// The FAST window of cell (i = row, j = column) in level coordinates: [x0, x1) x [y0, y1).
struct CellWindow {
  int x0, y0, x1, y1;
  bool skipped;
};

ORBGPU_HD inline CellWindow cell_window(const CellGrid& g, int i, int j) {
  CellWindow w{};
  w.y0 = g.min_y + i * g.cell_h;
  w.y1 = w.y0 + g.cell_h + kCellOverlap;
  w.x0 = g.min_x + j * g.cell_w;
  w.x1 = w.x0 + g.cell_w + kCellOverlap;
  // Rows are skipped 3 pixels before the end, columns 6 (ORB-SLAM3's asymmetric tests).
  w.skipped = w.y0 >= g.max_y - 3 || w.x0 >= g.max_x - 6;
  if (w.y1 > g.max_y) w.y1 = g.max_y;
  if (w.x1 > g.max_x) w.x1 = g.max_x;
  return w;
}

// The pixels cv::FAST tests inside a window: 3 pixels in from each side. The zones of the
// cells of a level tile the candidate area without overlap.
ORBGPU_HD inline PixelZone cell_zone(const CellWindow& w) {
  if (w.skipped) return PixelZone{0, 0, -1, -1};
  return PixelZone{w.x0 + kFastRadius, w.y0 + kFastRadius, w.x1 - 1 - kFastRadius,
                   w.y1 - 1 - kFastRadius};
}

}  // namespace orbgpu::arith
