#pragma once
// The main() of a tool: runs it and turns its exceptions into one error line and an exit status.

namespace orbgpu::tools {

// Silences OpenCV's logging (errors are the tool's to report), then returns run(argc, argv).
// A ToolError is printed as "<tool_name>: error: <message>" on stderr and its status returned;
// any other std::exception likewise, returning `failure_status`. Messages are made one line.
int tool_main(const char* tool_name, int failure_status, int (*run)(int, char**), int argc, char** argv);

}  // namespace orbgpu::tools
