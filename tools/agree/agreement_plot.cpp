#include <algorithm>
#include <array>
#include <cstdio>

#include <opencv2/imgproc.hpp>

#include "figures.hpp"

namespace orbgpu::agree {
namespace {

const cv::Scalar kBlack(0, 0, 0);
const cv::Scalar kGrid(225, 225, 225);
const cv::Scalar kExactColor(180, 100, 20);       // blue
const cv::Scalar kDescriptorColor(0, 140, 255);   // orange
constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;

// The lowest of a few round bounds that keeps every value visible.
double lower_bound_for(double min_value) {
  for (const double bound : {99.0, 95.0, 90.0, 80.0, 50.0})
    if (min_value >= bound + 0.05) return bound;
  return 0.0;
}

std::string number_text(double value, int decimals) {
  char text[32];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

void put_text(cv::Mat& img, const std::string& text, cv::Point origin, double scale = 0.45,
              const cv::Scalar& color = kBlack, int thickness = 1) {
  cv::putText(img, text, origin, kFont, scale, color, thickness, cv::LINE_AA);
}

int text_width(const std::string& text, double scale = 0.45) {
  int baseline = 0;
  return cv::getTextSize(text, kFont, scale, 1, &baseline).width;
}

}  // namespace

cv::Mat draw_agreement_plot(const std::vector<FrameRecord>& frames, const std::string& title) {
  const cv::Size canvas(960, 420);
  const cv::Rect plot(75, 62, canvas.width - 75 - 25, canvas.height - 62 - 60);
  cv::Mat img(canvas, CV_8UC3, cv::Scalar(255, 255, 255));

  std::vector<double> exact, descriptors;
  for (const FrameRecord& f : frames) {
    exact.push_back(f.agreement.exact_same_index_rate() * 100.0);
    descriptors.push_back(f.agreement.identical_descriptor_rate() * 100.0);
  }
  double min_value = 100.0;
  for (const double v : exact) min_value = std::min(min_value, v);
  for (const double v : descriptors) min_value = std::min(min_value, v);
  const double y_low = lower_bound_for(min_value);
  const double y_high = 100.0 + (100.0 - y_low) * 0.04;  // room above the 100% line
  const int n = static_cast<int>(frames.size());
  const double x_high = std::max(1, n - 1);

  const auto to_pixel = [&](double index, double value) {
    const double x = n == 1 ? plot.x + plot.width / 2.0 : plot.x + plot.width * index / x_high;
    const double y = plot.y + plot.height * (y_high - value) / (y_high - y_low);
    return cv::Point(static_cast<int>(x + 0.5), static_cast<int>(y + 0.5));
  };

  // Grid and y ticks: five steps from the lower bound to 100%.
  const int y_decimals = y_low >= 99.0 ? 1 : 0;
  for (int i = 0; i <= 5; ++i) {
    const double value = y_low + (100.0 - y_low) * i / 5.0;
    const cv::Point p = to_pixel(0, value);
    cv::line(img, {plot.x, p.y}, {plot.x + plot.width, p.y}, kGrid, 1);
    const std::string label = number_text(value, y_decimals);
    put_text(img, label, {plot.x - 8 - text_width(label), p.y + 5});
  }
  // X ticks: about eight frame indices.
  const int x_step = std::max(1, (n + 7) / 8);
  for (int i = 0; i < n; i += x_step) {
    const cv::Point p = to_pixel(i, y_low);
    cv::line(img, {p.x, plot.y + plot.height}, {p.x, plot.y + plot.height + 5}, kBlack, 1);
    const std::string label = std::to_string(i);
    put_text(img, label, {p.x - text_width(label) / 2, plot.y + plot.height + 22});
  }
  cv::rectangle(img, plot, kBlack, 1);

  const auto draw_series = [&](const std::vector<double>& values, const cv::Scalar& color, int thickness) {
    std::vector<cv::Point> points;
    for (int i = 0; i < n; ++i) points.push_back(to_pixel(i, values[static_cast<size_t>(i)]));
    if (points.size() > 1) cv::polylines(img, points, false, color, thickness, cv::LINE_AA);
    if (n <= 60)
      for (const cv::Point& p : points) cv::circle(img, p, thickness + 2, color, cv::FILLED, cv::LINE_AA);
  };
  draw_series(exact, kExactColor, 3);
  draw_series(descriptors, kDescriptorColor, 1);

  std::string shown_title = title;
  while (shown_title.size() > 4 && text_width(shown_title, 0.6) > canvas.width - 2 * plot.x)
    shown_title = shown_title.substr(0, shown_title.size() - 4) + "...";
  put_text(img, shown_title, {(canvas.width - text_width(shown_title, 0.6)) / 2, 24}, 0.6, kBlack, 1);
  put_text(img, "agreement [%]", {8, plot.y - 14});
  const std::string x_label = "frame (compared images, in order)";
  put_text(img, x_label, {plot.x + (plot.width - text_width(x_label)) / 2, canvas.height - 12});

  // Legend above the plot, right-aligned, so that it never hides data.
  const std::array<std::pair<std::string, cv::Scalar>, 2> legend = {
      std::pair<std::string, cv::Scalar>{"exact keypoints (same index)", kExactColor},
      std::pair<std::string, cv::Scalar>{"identical descriptors", kDescriptorColor}};
  int legend_x = plot.x + plot.width;
  for (auto it = legend.rbegin(); it != legend.rend(); ++it) legend_x -= 36 + text_width(it->first) + 20;
  for (const auto& [label, color] : legend) {
    cv::line(img, {legend_x, plot.y - 18}, {legend_x + 28, plot.y - 18}, color, 3, cv::LINE_AA);
    put_text(img, label, {legend_x + 36, plot.y - 14});
    legend_x += 36 + text_width(label) + 20;
  }
  return img;
}

}  // namespace orbgpu::agree
