#pragma once
// A one-line progress bar on stderr, redrawn in place (only when stderr is a terminal).
#include <cstddef>
#include <string>

namespace orbgpu::tools {

class ProgressLine {
 public:
  ProgressLine(std::size_t total, bool enabled);
  void update(std::size_t done, const std::string& status);
  void finish();

 private:
  std::size_t total_;
  bool enabled_;
  bool drawn_ = false;
};

}  // namespace orbgpu::tools
