#include "common/tool_main.hpp"

#include <exception>
#include <iostream>
#include <string>

#include <opencv2/core/utils/logger.hpp>

#include "common/tool_error.hpp"

namespace orbgpu::tools {
namespace {

// OpenCV's messages end in a newline and may span lines; the error report is one line.
std::string one_line(std::string message) {
  for (char& c : message)
    if (c == '\n' || c == '\r') c = ' ';
  while (!message.empty() && message.back() == ' ') message.pop_back();
  return message;
}

}  // namespace

int tool_main(const char* tool_name, int failure_status, int (*run)(int, char**), int argc, char** argv) {
  cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT);  // errors are ours to report
  try {
    return run(argc, argv);
  } catch (const ToolError& e) {
    std::cerr << tool_name << ": error: " << one_line(e.what()) << '\n';
    return e.status();
  } catch (const std::exception& e) {
    std::cerr << tool_name << ": error: " << one_line(e.what()) << '\n';
    return failure_status;
  }
}

}  // namespace orbgpu::tools
