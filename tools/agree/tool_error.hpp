#pragma once
// A failure orbgpu-agree reports as one "orbgpu-agree: error: ..." line and an exit status
// (ToolError and usage_error are common/tool_error.hpp's).
#include "common/tool_error.hpp"

namespace orbgpu::agree {

enum ExitStatus : int {
  kExitSuccess = 0,
  kExitFailed = 1,          // an unexpected failure
  kExitUsageError = 2,      // bad options, unreadable inputs, no backend, nothing compared
  kExitBelowRequired = 3,   // --require was not met
};
static_assert(kExitUsageError == tools::kUsageErrorStatus, "usage_error() exits with kExitUsageError");

using tools::ToolError;
using tools::usage_error;

}  // namespace orbgpu::agree
