#pragma once
// The one-line human summary orbgpu-extract prints per image.
#include <string>

#include <opencv2/core.hpp>

#include "orbgpu/features.hpp"

namespace orbgpu::tools {

// "<name>: <w>x<h>, <n> keypoints (<mono> mono), per octave [a b c ...], <t> ms"
std::string extraction_summary(const std::string& name, cv::Size size, const Features& features,
                               int nlevels, double milliseconds);

}  // namespace orbgpu::tools
