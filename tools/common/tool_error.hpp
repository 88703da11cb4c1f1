#pragma once
// A failure a tool reports as one "<tool>: error: ..." line and an exit status. Each tool names
// its own statuses (its ExitStatus enum); status 2 means invalid usage in all of them.
#include <stdexcept>
#include <string>

namespace orbgpu::tools {

// The exit status of usage_error: bad options, unreadable inputs, unwritable outputs.
constexpr int kUsageErrorStatus = 2;

class ToolError : public std::runtime_error {
 public:
  ToolError(int status, const std::string& message) : std::runtime_error(message), status_(status) {}
  int status() const { return status_; }

 private:
  int status_;
};

[[noreturn]] inline void usage_error(const std::string& message) { throw ToolError(kUsageErrorStatus, message); }

}  // namespace orbgpu::tools
