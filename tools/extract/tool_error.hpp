#pragma once
// A failure the tool reports as one "orbgpu-extract: error: ..." line and an exit status.
#include <stdexcept>
#include <string>

namespace orbgpu::tools {

enum ExitStatus : int {
  kExitSuccess = 0,
  kExitExtractionFailed = 1,
  kExitUsageError = 2,  // bad options, unreadable inputs, unwritable outputs, no backend
};

class ToolError : public std::runtime_error {
 public:
  ToolError(ExitStatus status, const std::string& message)
      : std::runtime_error(message), status_(status) {}
  ExitStatus status() const { return status_; }

 private:
  ExitStatus status_;
};

[[noreturn]] inline void usage_error(const std::string& message) {
  throw ToolError(kExitUsageError, message);
}

}  // namespace orbgpu::tools
