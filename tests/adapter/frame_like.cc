#include "frame_like.h"

#include <thread>

namespace orbgpu_adapter_test {

FrameLike::FrameLike(const cv::Mat& imLeft, const cv::Mat& imRight,
                     ORB_SLAM3::ORBextractor* extractorLeft,
                     ORB_SLAM3::ORBextractor* extractorRight)
    : monoLeft(-2), monoRight(-2), mpORBextractorLeft(extractorLeft),
      mpORBextractorRight(extractorRight) {
  CopyScaleInfo();
  std::thread threadLeft(&FrameLike::ExtractORB, this, 0, imLeft, 0, 0);
  std::thread threadRight(&FrameLike::ExtractORB, this, 1, imRight, 0, 0);
  threadLeft.join();
  threadRight.join();
}

FrameLike::FrameLike(const cv::Mat& imLeft, const cv::Mat& imRight,
                     ORB_SLAM3::ORBextractor* extractorLeft,
                     ORB_SLAM3::ORBextractor* extractorRight, float bf, float fx)
    : FrameLike(imLeft, imRight, extractorLeft, extractorRight) {
  if (mvKeys.empty()) return;  // the Frame returns before matching
  ORB_SLAM3::ComputeStereoMatches(mpORBextractorLeft, mpORBextractorRight, mvKeys, mDescriptors,
                                  mvKeysRight, mDescriptorsRight, bf, fx, mvuRight, mvDepth);
}

FrameLike::FrameLike(const cv::Mat& imGray, ORB_SLAM3::ORBextractor* extractor)
    : monoLeft(-2), monoRight(-2), mpORBextractorLeft(extractor), mpORBextractorRight(0) {
  CopyScaleInfo();
  ExtractORB(0, imGray, 0, 1000);
}

FrameLike::FrameLike(const cv::Mat& imLeft, ORB_SLAM3::ORBextractor* extractor, int x0, int x1)
    : monoLeft(-2), monoRight(-2), mpORBextractorLeft(extractor), mpORBextractorRight(0) {
  CopyScaleInfo();
  ExtractORB(0, imLeft, x0, x1);
}

void FrameLike::ExtractORB(int flag, const cv::Mat& im, const int x0, const int x1) {
  std::vector<int> vLapping = {x0, x1};
  if (flag == 0)
    monoLeft = (*mpORBextractorLeft)(im, cv::Mat(), mvKeys, mDescriptors, vLapping);
  else
    monoRight = (*mpORBextractorRight)(im, cv::Mat(), mvKeysRight, mDescriptorsRight, vLapping);
}

void FrameLike::CopyScaleInfo() {
  mnScaleLevels = mpORBextractorLeft->GetLevels();
  mfScaleFactor = mpORBextractorLeft->GetScaleFactor();
  mvScaleFactors = mpORBextractorLeft->GetScaleFactors();
  mvInvScaleFactors = mpORBextractorLeft->GetInverseScaleFactors();
  mvLevelSigma2 = mpORBextractorLeft->GetScaleSigmaSquares();
  mvInvLevelSigma2 = mpORBextractorLeft->GetInverseScaleSigmaSquares();
}

}  // namespace orbgpu_adapter_test
