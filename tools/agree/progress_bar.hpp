#pragma once
// A one-line progress bar on stderr, drawn only when stderr is a terminal.
#include <cstddef>
#include <optional>
#include <string>

namespace orbgpu::agree {

class ProgressBar {
 public:
  // Draws nothing unless `enabled` and stderr is a TTY; `total` may be unknown (videos).
  ProgressBar(bool enabled, std::optional<std::size_t> total);
  ~ProgressBar();
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  void update(std::size_t frames_done, double exact_rate);
  // Prints a line (a warning) above the bar.
  void print_line(const std::string& line);
  // Removes the bar from the terminal.
  void finish();

 private:
  void clear_line();

  bool drawing_;
  std::optional<std::size_t> total_;
  bool drawn_ = false;
};

}  // namespace orbgpu::agree
