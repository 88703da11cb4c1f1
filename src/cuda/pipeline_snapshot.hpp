#pragma once
// The intermediate results of a frame's last run, per level of image 0 (tests and diagnosis).
#include <vector>

#include <opencv2/core.hpp>

#include "orbgpu/arith/octree.hpp"

namespace orbgpu {

struct PipelineSnapshot {
  std::vector<cv::Mat> scores;                              // CV_16S FAST score maps
  std::vector<std::vector<arith::Candidate>> candidates;    // gathered, in quadtree input order
  std::vector<std::vector<arith::Candidate>> keypoints;     // kept by the quadtree, level pixels
};

}  // namespace orbgpu
