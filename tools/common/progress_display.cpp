#include "common/progress_display.hpp"

#include <unistd.h>

#include <algorithm>

namespace orbgpu::tools {

ProgressDisplay::Mode ProgressDisplay::mode_for_stderr(bool enabled) {
  if (!enabled) return Mode::off;
  return ::isatty(STDERR_FILENO) == 1 ? Mode::terminal : Mode::log;
}

ProgressDisplay::ProgressDisplay(Mode mode, Intervals intervals, std::FILE* out)
    : mode_(mode), intervals_(intervals), out_(out) {}

ProgressDisplay::~ProgressDisplay() { finish(); }

void ProgressDisplay::update(std::size_t done, std::optional<std::size_t> total, const Text& text) {
  if (mode_ == Mode::off || total == std::size_t{0}) return;
  const Clock::time_point now = Clock::now();
  const double since_line = std::chrono::duration<double>(now - last_line_).count();
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  if (mode_ == Mode::terminal) {
    const bool last = total && done >= *total;
    if (!last && drawn_ && since_line < intervals_.redraw_s) return;
    std::string bar;
    if (total) {
      constexpr std::size_t kWidth = 30;
      bar.assign(kWidth * std::min(done, *total) / *total, '#');
      bar.resize(kWidth, '.');
      bar = "[" + bar + "] ";
    }
    std::fprintf(out_, "\r%s%s\033[K", bar.c_str(), text(mode_, elapsed).c_str());
    std::fflush(out_);
    drawn_ = true;
  } else {
    if (total) {
      const std::size_t tenth = 10 * std::min(done, *total) / *total;
      if (tenth <= last_tenth_ && since_line < intervals_.log_s && done != *total) return;
      last_tenth_ = tenth;
    } else if (logged_ && since_line < intervals_.log_s) {
      return;
    }
    std::fprintf(out_, "%s\n", text(mode_, elapsed).c_str());
    std::fflush(out_);
    logged_ = true;
  }
  last_line_ = now;
}

const char* ProgressDisplay::interrupt() {
  if (!drawn_) return "";
  drawn_ = false;
  return "\n";
}

void ProgressDisplay::finish() {
  std::fputs(interrupt(), out_);
  std::fflush(out_);
}

}  // namespace orbgpu::tools
