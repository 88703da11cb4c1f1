#pragma once
// A failure the tool reports as one "orbgpu-extract: error: ..." line and an exit status
// (ToolError and usage_error are common/tool_error.hpp's).
#include "common/tool_error.hpp"

namespace orbgpu::tools {

enum ExitStatus : int {
  kExitSuccess = 0,
  kExitExtractionFailed = 1,
  kExitUsageError = 2,  // bad options, unreadable inputs, unwritable outputs, no backend
};
static_assert(kExitUsageError == kUsageErrorStatus, "usage_error() exits with kExitUsageError");

}  // namespace orbgpu::tools
