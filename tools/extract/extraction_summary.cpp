#include "extraction_summary.hpp"

#include <cstdio>
#include <vector>

namespace orbgpu::tools {

std::string extraction_summary(const std::string& name, cv::Size size, const Features& features,
                               int nlevels, double milliseconds) {
  std::vector<int> per_octave(static_cast<size_t>(nlevels), 0);
  for (const cv::KeyPoint& k : features.keypoints)
    if (k.octave >= 0 && k.octave < nlevels) ++per_octave[static_cast<size_t>(k.octave)];
  std::string octaves;
  for (const int count : per_octave) octaves += (octaves.empty() ? "" : " ") + std::to_string(count);
  char time[32];
  std::snprintf(time, sizeof time, "%.2f", milliseconds);
  return name + ": " + std::to_string(size.width) + "x" + std::to_string(size.height) + ", " +
         std::to_string(features.keypoints.size()) + " keypoints (" + std::to_string(features.mono_count) +
         " mono), per octave [" + octaves + "], " + time + " ms";
}

}  // namespace orbgpu::tools
