#include "progress_bar.hpp"

#include <unistd.h>

#include <algorithm>
#include <iostream>

#include "percent_text.hpp"

namespace orbgpu::agree {

ProgressBar::ProgressBar(bool enabled, std::optional<std::size_t> total)
    : drawing_(enabled && ::isatty(STDERR_FILENO) == 1), total_(total) {}

ProgressBar::~ProgressBar() { finish(); }

void ProgressBar::clear_line() {
  if (!drawn_) return;
  std::cerr << "\r\033[K";
  drawn_ = false;
}

void ProgressBar::update(std::size_t frames_done, double exact_rate) {
  if (!drawing_) return;
  constexpr int kWidth = 30;
  std::string line = "\r\033[K";
  if (total_ && *total_ > 0) {
    const std::size_t shown = std::min(frames_done, *total_);
    const int filled = static_cast<int>(kWidth * shown / *total_);
    line += "[" + std::string(static_cast<size_t>(filled), '#') + std::string(static_cast<size_t>(kWidth - filled), '.') +
            "] " + std::to_string(shown) + "/" + std::to_string(*total_) + " frames";
  } else {
    line += std::to_string(frames_done) + " frames";
  }
  line += ", exact " + percent_text(exact_rate);
  std::cerr << line << std::flush;
  drawn_ = true;
}

void ProgressBar::print_line(const std::string& line) {
  clear_line();
  std::cerr << line << '\n';
}

void ProgressBar::finish() {
  clear_line();
  std::cerr << std::flush;
}

}  // namespace orbgpu::agree
