#pragma once
// A failure orbgpu-agree reports as one "orbgpu-agree: error: ..." line and an exit status.
#include <stdexcept>
#include <string>

namespace orbgpu::agree {

enum ExitStatus : int {
  kExitSuccess = 0,
  kExitFailed = 1,          // an unexpected failure
  kExitUsageError = 2,      // bad options, unreadable inputs, no backend, nothing compared
  kExitBelowRequired = 3,   // --require was not met
};

class ToolError : public std::runtime_error {
 public:
  ToolError(ExitStatus status, const std::string& message) : std::runtime_error(message), status_(status) {}
  ExitStatus status() const { return status_; }

 private:
  ExitStatus status_;
};

[[noreturn]] inline void usage_error(const std::string& message) { throw ToolError(kExitUsageError, message); }

}  // namespace orbgpu::agree
