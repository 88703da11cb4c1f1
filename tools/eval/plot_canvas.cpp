#include "plot_canvas.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include <opencv2/imgproc.hpp>

namespace orbgpu::eval_tool {
namespace {

constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
const cv::Scalar kInk(40, 40, 40);
const cv::Scalar kGrid(225, 225, 225);

// A 1-2-5 tick step giving about `count` intervals over `range`.
double tick_step(double range, int count) {
  const double raw = range / count;
  const double decade = std::pow(10.0, std::floor(std::log10(raw)));
  for (const double m : {1.0, 2.0, 5.0})
    if (m * decade >= raw) return m * decade;
  return 10 * decade;
}

std::string tick_text(double value, double step) {
  const int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, std::abs(value) < step * 1e-6 ? 0.0 : value);
  return buffer;
}

void text(cv::Mat& image, const std::string& s, cv::Point at, double scale, const cv::Scalar& color,
          bool centre = false, bool right = false) {
  int baseline = 0;
  const cv::Size size = cv::getTextSize(s, kFont, scale, 1, &baseline);
  if (centre) at.x -= size.width / 2;
  if (right) at.x -= size.width;
  cv::putText(image, s, at, kFont, scale, color, 1, cv::LINE_AA);
}

}  // namespace

cv::Scalar series_color(std::size_t index) {
  static const cv::Scalar colors[] = {{200, 100, 20}, {30, 90, 230}, {60, 160, 40}, {160, 60, 160},
                                      {20, 160, 200}, {120, 120, 120}, {90, 50, 140}, {0, 200, 255}};
  return colors[index % (sizeof colors / sizeof colors[0])];
}

PlotPanel::PlotPanel(cv::Mat& image, cv::Rect area)
    : image_(image), area_(area), plot_(area.x + 80, area.y + 40, area.width - 110, area.height - 95) {}

cv::Point PlotPanel::to_pixel(const cv::Point2d& p) const {
  const double u = (p.x - x0_) / (x1_ - x0_), v = (p.y - y0_) / (y1_ - y0_);
  return {plot_.x + static_cast<int>(std::lround(u * plot_.width)),
          plot_.y + plot_.height - static_cast<int>(std::lround(v * plot_.height))};
}

void PlotPanel::draw(const std::vector<Series>& series, const std::string& title, const std::string& x_label,
                     const std::string& y_label, bool equal_aspect, bool y_from_zero) {
  double lo_x = std::numeric_limits<double>::infinity(), hi_x = -lo_x, lo_y = lo_x, hi_y = -lo_x;
  for (const Series& s : series)
    for (const cv::Point2d& p : s.points) {
      lo_x = std::min(lo_x, p.x), hi_x = std::max(hi_x, p.x);
      lo_y = std::min(lo_y, p.y), hi_y = std::max(hi_y, p.y);
    }
  if (!std::isfinite(lo_x)) lo_x = 0, hi_x = 1, lo_y = 0, hi_y = 1;
  if (y_from_zero) lo_y = std::min(lo_y, 0.0);
  const auto widen = [](double& lo, double& hi) {
    const double pad = hi > lo ? 0.04 * (hi - lo) : std::max(1e-3, 0.1 * std::abs(lo));
    lo -= pad, hi += pad;
  };
  widen(lo_x, hi_x);
  if (y_from_zero && lo_y >= 0) {
    hi_y = hi_y > 0 ? hi_y * 1.08 : 1.0;
    lo_y = 0;
  } else {
    widen(lo_y, hi_y);
  }
  if (equal_aspect) {  // grow the short side so that both axes have the same metres per pixel
    const double per_px = std::max((hi_x - lo_x) / plot_.width, (hi_y - lo_y) / plot_.height);
    const double cx = 0.5 * (lo_x + hi_x), cy = 0.5 * (lo_y + hi_y);
    lo_x = cx - 0.5 * per_px * plot_.width, hi_x = cx + 0.5 * per_px * plot_.width;
    lo_y = cy - 0.5 * per_px * plot_.height, hi_y = cy + 0.5 * per_px * plot_.height;
  }
  x0_ = lo_x, x1_ = hi_x, y0_ = lo_y, y1_ = hi_y;

  cv::rectangle(image_, area_, cv::Scalar(255, 255, 255), cv::FILLED);
  const double sx = tick_step(x1_ - x0_, 6), sy = tick_step(y1_ - y0_, 5);
  for (double x = std::ceil(x0_ / sx) * sx; x <= x1_; x += sx) {
    const int px = to_pixel({x, y0_}).x;
    cv::line(image_, {px, plot_.y}, {px, plot_.y + plot_.height}, kGrid, 1);
    text(image_, tick_text(x, sx), {px, plot_.y + plot_.height + 18}, 0.42, kInk, true);
  }
  for (double y = std::ceil(y0_ / sy) * sy; y <= y1_; y += sy) {
    const int py = to_pixel({x0_, y}).y;
    cv::line(image_, {plot_.x, py}, {plot_.x + plot_.width, py}, kGrid, 1);
    text(image_, tick_text(y, sy), {plot_.x - 6, py + 5}, 0.42, kInk, false, true);
  }
  cv::rectangle(image_, plot_, kInk, 1);
  text(image_, title, {plot_.x + plot_.width / 2, area_.y + 26}, 0.6, kInk, true);
  text(image_, x_label, {plot_.x + plot_.width / 2, plot_.y + plot_.height + 42}, 0.5, kInk, true);
  // Vertical label: drawn horizontally into a strip, then rotated.
  cv::Mat strip(24, plot_.height, image_.type(), cv::Scalar(255, 255, 255));
  text(strip, y_label, {plot_.height / 2, 17}, 0.5, kInk, true);
  cv::Mat rotated;
  cv::rotate(strip, rotated, cv::ROTATE_90_COUNTERCLOCKWISE);
  rotated.copyTo(image_(cv::Rect(area_.x + 4, plot_.y, rotated.cols, rotated.rows)));

  cv::Mat clip = image_(plot_);
  const cv::Point offset(plot_.x, plot_.y);
  for (const Series& s : series) {
    std::vector<cv::Point> pixels;
    for (const cv::Point2d& p : s.points) pixels.push_back(to_pixel(p) - offset);
    if (s.markers) {
      for (const cv::Point& p : pixels) cv::circle(clip, p, 4, s.color, cv::FILLED, cv::LINE_AA);
    }
    if (pixels.size() >= 2) cv::polylines(clip, pixels, false, s.color, s.thickness, cv::LINE_AA);
  }
  draw_legend(series);
}

void PlotPanel::draw_legend(const std::vector<Series>& series) {
  std::vector<std::pair<std::string, cv::Scalar>> entries;
  int width = 0;
  for (const Series& s : series) {
    if (s.label.empty()) continue;
    const std::string label = s.label.size() > 30 ? s.label.substr(0, 27) + "..." : s.label;
    int baseline = 0;
    width = std::max(width, cv::getTextSize(label, kFont, 0.45, 1, &baseline).width);
    entries.emplace_back(label, s.color);
  }
  if (entries.empty()) return;
  // In the top corner that hides the fewest data points; the white box keeps it readable.
  const cv::Size size(width + 44, 20 * static_cast<int>(entries.size()) + 8);
  const cv::Rect right(plot_.x + plot_.width - size.width - 8, plot_.y + 6, size.width, size.height);
  const cv::Rect left(plot_.x + 8, plot_.y + 6, size.width, size.height);
  const auto hidden = [&](const cv::Rect& r) {
    std::size_t count = 0;
    for (const Series& s : series)
      for (const cv::Point2d& p : s.points) count += r.contains(to_pixel(p)) ? 1 : 0;
    return count;
  };
  const cv::Rect box = hidden(left) < hidden(right) ? left : right;
  cv::rectangle(image_, box, cv::Scalar(255, 255, 255), cv::FILLED);
  cv::rectangle(image_, box, kGrid, 1);
  int y = box.y + 19;
  for (const auto& [label, color] : entries) {
    cv::line(image_, {box.x + 8, y - 5}, {box.x + 32, y - 5}, color, 3, cv::LINE_AA);
    text(image_, label, {box.x + 38, y}, 0.45, kInk);
    y += 20;
  }
}

}  // namespace orbgpu::eval_tool
