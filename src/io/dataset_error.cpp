#include "orbgpu/io/euroc.hpp"

#include <utility>

namespace orbgpu::io {
namespace {

std::string format_message(const std::filesystem::path& file, std::size_t line,
                           const std::string& reason) {
  std::string location = file.string();
  if (line > 0) location += ":" + std::to_string(line);
  return location + ": " + reason;
}

}  // namespace

DatasetError::DatasetError(std::filesystem::path file, std::size_t line, const std::string& reason)
    : std::runtime_error(format_message(file, line, reason)), file_(std::move(file)), line_(line) {}

}  // namespace orbgpu::io
