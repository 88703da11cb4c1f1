// A cut-down ORB-SLAM3 Frame: it calls the extractor exactly as Frame's stereo and monocular
// constructors do. Compiled as C++11 (see CMakeLists.txt), like ORB-SLAM3's own sources.
#ifndef ORBGPU_TESTS_ADAPTER_FRAME_LIKE_H
#define ORBGPU_TESTS_ADAPTER_FRAME_LIKE_H

#include <vector>

#include "ORBextractor.h"
#include "ORBstereo.h"

namespace orbgpu_adapter_test {

class FrameLike {
 public:
  // Pinhole stereo: left and right extracted on two threads, lapping area {0, 0} each.
  FrameLike(const cv::Mat& imLeft, const cv::Mat& imRight, ORB_SLAM3::ORBextractor* extractorLeft,
            ORB_SLAM3::ORBextractor* extractorRight);
  // The same, then stereo matching as the Frame's ComputeStereoMatches() (mbf, fx as Frame has).
  FrameLike(const cv::Mat& imLeft, const cv::Mat& imRight, ORB_SLAM3::ORBextractor* extractorLeft,
            ORB_SLAM3::ORBextractor* extractorRight, float bf, float fx);
  // Monocular: lapping area {0, 1000}.
  FrameLike(const cv::Mat& imGray, ORB_SLAM3::ORBextractor* extractor);
  // Fisheye stereo passes the cameras' overlap range; here only the left image, with x0..x1.
  FrameLike(const cv::Mat& imLeft, ORB_SLAM3::ORBextractor* extractor, int x0, int x1);

  std::vector<cv::KeyPoint> mvKeys, mvKeysRight;
  std::vector<float> mvuRight, mvDepth;
  cv::Mat mDescriptors, mDescriptorsRight;
  int monoLeft, monoRight;

  // Copied from the extractor, as Frame does.
  int mnScaleLevels;
  float mfScaleFactor;
  std::vector<float> mvScaleFactors, mvInvScaleFactors, mvLevelSigma2, mvInvLevelSigma2;

 private:
  void ExtractORB(int flag, const cv::Mat& im, const int x0, const int x1);
  void CopyScaleInfo();

  ORB_SLAM3::ORBextractor* mpORBextractorLeft;
  ORB_SLAM3::ORBextractor* mpORBextractorRight;
};

}  // namespace orbgpu_adapter_test

#endif
