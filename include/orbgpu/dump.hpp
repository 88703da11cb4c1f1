#pragma once
// The golden dump format (tests/data/golden README): a header line
// "# n=<n> monoIndex=<m> w=<cols> h=<rows>" then one tab-separated line per keypoint
// "index x y size angle response octave descriptor-hex", floats printed with %.9g.
#include <iosfwd>
#include <string>

#include <opencv2/core.hpp>

#include "orbgpu/features.hpp"

namespace orbgpu {

std::string format_dump(const Features& features, cv::Size image_size);
void write_dump(const std::string& path, const Features& features, cv::Size image_size);

struct Dump {
  Features features;
  cv::Size image_size;
};
// Throws std::runtime_error naming the file and line for malformed input.
Dump parse_dump(std::istream& in, const std::string& name);
Dump read_dump(const std::string& path);

}  // namespace orbgpu
