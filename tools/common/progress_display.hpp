#pragma once
// Progress of a long run (orbgpu-synth, orbgpu-slam, orbgpu-agree). On a terminal: one line
// "[bar] text" redrawn in place, at most every `redraw_interval_s` (the last update always).
// Otherwise (a log file, a pipe, CI): a plain line at every tenth of the work, at least every
// `log_interval_s` and at the end, so logs are not silent until the run finishes. Where the
// total is unknown (a video), no bar and no tenths: the first update and then one at least every
// `log_interval_s`. Only what is printed depends on time, never what the run computes.
#include <chrono>
#include <cstddef>
#include <cstdio>
#include <functional>
#include <optional>
#include <string>

namespace orbgpu::tools {

class ProgressDisplay {
 public:
  enum class Mode { off, terminal, log };
  struct Intervals {
    double redraw_s = 0;  ///< terminal: least time between two redraws
    double log_s = 10;    ///< log: most time between two lines
  };
  /// What to print after the bar (terminal) or as the whole line without its newline (log),
  /// given the mode and the seconds since the display was made; called only when printing.
  using Text = std::function<std::string(Mode mode, double elapsed_s)>;

  /// `off` unless `enabled`, else `terminal` or `log` depending on whether stderr is a terminal.
  static Mode mode_for_stderr(bool enabled);

  ProgressDisplay(Mode mode, Intervals intervals, std::FILE* out = stderr);
  ProgressDisplay(const ProgressDisplay&) = delete;
  ProgressDisplay& operator=(const ProgressDisplay&) = delete;
  ~ProgressDisplay();

  /// `total` nullopt: unknown; a known total of 0 prints nothing.
  void update(std::size_t done, std::optional<std::size_t> total, const Text& text);
  /// What to print before another message: a newline when the bar is drawn (it is then redrawn
  /// on the next update), else nothing.
  const char* interrupt();
  /// Ends the redrawn line (called by the destructor too).
  void finish();

 private:
  using Clock = std::chrono::steady_clock;
  Mode mode_;
  Intervals intervals_;
  std::FILE* out_;
  Clock::time_point start_ = Clock::now();
  Clock::time_point last_line_ = start_;
  std::size_t last_tenth_ = 0;
  bool drawn_ = false;
  bool logged_ = false;
};

}  // namespace orbgpu::tools
