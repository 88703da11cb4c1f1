#include "portable_stages.hpp"

#include <stdexcept>

#include "orbgpu/arith/border.hpp"
#include "orbgpu/arith/fast.hpp"
#include "orbgpu/arith/gaussian.hpp"
#include "orbgpu/arith/resize.hpp"

namespace orbgpu::portable {

void downscale(const cv::Mat& src, cv::Mat& dst) {
  CV_Assert(src.type() == CV_8UC1 && dst.type() == CV_8UC1);
  const int W = src.cols, H = src.rows, w = dst.cols, h = dst.rows;
  if (w > W || h > H) throw std::invalid_argument("portable::downscale: destination larger than source");
  const int pitch = static_cast<int>(src.step);
  switch (arith::resize_kind(W, H, w, h)) {
    case arith::ResizeKind::Copy:
      src.copyTo(dst);
      return;
    case arith::ResizeKind::Area2x:
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) dst.at<std::uint8_t>(y, x) = arith::area2x_pixel(src.data, pitch, x, y);
      return;
    case arith::ResizeKind::Linear:
      break;
  }
  const double sx = arith::resize_scale(W, w), sy = arith::resize_scale(H, h);
  std::vector<arith::ResizeXTap> xt(w);
  for (int x = 0; x < w; ++x) xt[x] = arith::resize_x_tap(x, sx, W);
  std::vector<int> h0(w), h1(w);
  for (int y = 0; y < h; ++y) {
    const arith::ResizeYTap yt = arith::resize_y_tap(y, sy, H);
    const std::uint8_t* r0 = src.ptr<std::uint8_t>(yt.r0);
    const std::uint8_t* r1 = src.ptr<std::uint8_t>(yt.r1);
    std::uint8_t* out = dst.ptr<std::uint8_t>(y);
    for (int x = 0; x < w; ++x)
      out[x] = arith::resize_combine(arith::resize_row_sum(r0, xt[x]), arith::resize_row_sum(r1, xt[x]), yt);
  }
}

void make_border(const cv::Mat& source, cv::Mat& padded, int border, bool isolated) {
  CV_Assert(source.type() == CV_8UC1);
  CV_Assert(padded.rows == source.rows + 2 * border && padded.cols == source.cols + 2 * border);
  if (source.empty()) {  // nothing to reflect
    padded.setTo(0);
    return;
  }
  // Without BORDER_ISOLATED the border takes the parent image's real pixels where a sub-view
  // has neighbours, and reflects only beyond them (what cv::copyMakeBorder does).
  cv::Mat region = source;
  int top = border, left = border;  // border rows/columns still to reflect above and left
  if (!isolated && source.isSubmatrix()) {
    cv::Size whole;
    cv::Point ofs;
    source.locateROI(whole, ofs);
    const int dtop = std::min(ofs.y, border);
    const int dbottom = std::min(whole.height - source.rows - ofs.y, border);
    const int dleft = std::min(ofs.x, border);
    const int dright = std::min(whole.width - source.cols - ofs.x, border);
    region.adjustROI(dtop, dbottom, dleft, dright);
    top -= dtop;
    left -= dleft;
  }
  // Read every source pixel before writing: `source` may be a view into `padded`.
  const cv::Mat copy = region.clone();
  for (int y = 0; y < padded.rows; ++y) {
    const std::uint8_t* src_row = copy.ptr<std::uint8_t>(arith::reflect101(y - top, copy.rows));
    std::uint8_t* out = padded.ptr<std::uint8_t>(y);
    for (int x = 0; x < padded.cols; ++x) out[x] = src_row[arith::reflect101(x - left, copy.cols)];
  }
}

void fast_window(const cv::Mat& window, int threshold, std::vector<arith::Candidate>& out) {
  out.clear();
  const int cw = window.cols, ch = window.rows;
  const arith::PixelZone zone{arith::kFastRadius, arith::kFastRadius, cw - 1 - arith::kFastRadius,
                              ch - 1 - arith::kFastRadius};
  if (zone.empty()) return;
  const int t = arith::fast_clamp_threshold(threshold);
  std::vector<int> scores(static_cast<size_t>(cw) * ch, 0);
  const int pitch = static_cast<int>(window.step);
  for (int v = zone.y0; v <= zone.y1; ++v)
    for (int u = zone.x0; u <= zone.x1; ++u)
      scores[v * cw + u] = arith::fast_screened_score(window.ptr<std::uint8_t>(v) + u, pitch, t);
  for (int v = zone.y0; v <= zone.y1; ++v)
    for (int u = zone.x0; u <= zone.x1; ++u)
      if (arith::fast_keep(scores.data(), cw, u, v, zone, t))
        out.push_back({static_cast<float>(u), static_cast<float>(v),
                       static_cast<float>(scores[v * cw + u])});
}

void gaussian_blur(const cv::Mat& src, cv::Mat& dst) {
  CV_Assert(src.type() == CV_8UC1);
  const int w = src.cols, h = src.rows;
  cv::Mat sums(h, w, CV_32S);
  for (int y = 0; y < h; ++y) {
    const std::uint8_t* row = src.ptr<std::uint8_t>(y);
    int* s = sums.ptr<int>(y);
    for (int x = 0; x < w; ++x) s[x] = arith::gauss_row_sum(row, x, w);
  }
  dst.create(h, w, CV_8UC1);
  int column[7];
  for (int y = 0; y < h; ++y) {
    const int* rows[7];
    for (int j = 0; j < 7; ++j) rows[j] = sums.ptr<int>(arith::reflect101(y + j - 3, h));
    std::uint8_t* out = dst.ptr<std::uint8_t>(y);
    for (int x = 0; x < w; ++x) {
      for (int j = 0; j < 7; ++j) column[j] = rows[j][x];
      out[x] = arith::gauss_finish(column);
    }
  }
}

}  // namespace orbgpu::portable
