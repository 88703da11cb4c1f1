// Extracts from a synthetic image through the installed adapter; exits 0 on success.
#include <iostream>
#include <vector>

#include "ORBextractor.h"

int main() {
  cv::Mat image(480, 640, CV_8UC1);
  cv::RNG rng(7);
  rng.fill(image, cv::RNG::UNIFORM, 0, 256);
  cv::GaussianBlur(image, image, cv::Size(5, 5), 1.5);

  ORB_SLAM3::ORBextractor extractor(1000, 1.2f, 8, 20, 7);
  std::vector<cv::KeyPoint> keypoints;
  cv::Mat descriptors;
  std::vector<int> lapping = {0, 0};
  const int mono = extractor(image, cv::Mat(), keypoints, descriptors, lapping);
  std::cout << "consumer: " << mono << " keypoints, " << extractor.GetLevels() << " levels\n";
  const bool ok = mono > 0 && mono == static_cast<int>(keypoints.size()) &&
                  descriptors.rows == mono &&
                  extractor.mvImagePyramid.size() == static_cast<size_t>(extractor.GetLevels());
  return ok ? 0 : 1;
}
