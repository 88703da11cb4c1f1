#pragma once
// A minimal line-plot panel drawn with OpenCV: axes with round ticks, polylines and a legend.
#include <string>
#include <utility>
#include <vector>

#include <opencv2/core.hpp>

namespace orbgpu::eval_tool {

struct Series {
  std::string label;
  std::vector<cv::Point2d> points;  ///< data coordinates
  cv::Scalar color;
  int thickness = 2;
  bool markers = false;
};

/// A panel occupying `area` of `image`. Data ranges are taken from the series.
class PlotPanel {
 public:
  PlotPanel(cv::Mat& image, cv::Rect area);

  /// Draws axes, grid, labels and the series. `equal_aspect` keeps one metre the same length on
  /// both axes (top views).
  void draw(const std::vector<Series>& series, const std::string& title, const std::string& x_label,
            const std::string& y_label, bool equal_aspect = false, bool y_from_zero = false);

 private:
  cv::Point to_pixel(const cv::Point2d& p) const;
  void draw_legend(const std::vector<Series>& series);

  cv::Mat& image_;
  cv::Rect area_;
  cv::Rect plot_;  ///< the data rectangle inside `area_`
  double x0_ = 0, x1_ = 1, y0_ = 0, y1_ = 1;
};

/// Distinct BGR colours for the estimates (the ground truth is drawn in black).
cv::Scalar series_color(std::size_t index);

}  // namespace orbgpu::eval_tool
