/**
 * ORB-SLAM3's rectified-stereo matching (Frame::ComputeStereoMatches), backed by orbgpu and
 * bit-identical to it. Kept to C++11 and free of orbgpu headers, like ORBextractor.h.
 *
 * In a user's Frame.cc, the stereo constructor's call
 *     ComputeStereoMatches();
 * becomes
 *     ORB_SLAM3::ComputeStereoMatches(mpORBextractorLeft, mpORBextractorRight, mvKeys,
 *         mDescriptors, mvKeysRight, mDescriptorsRight, mbf, fx, mvuRight, mvDepth);
 */
#ifndef ORBSTEREO_H
#define ORBSTEREO_H

#include <vector>

#include <opencv2/core.hpp>

#include "ORBextractor.h"

namespace ORB_SLAM3 {

// Fills mvuRight and mvDepth (one entry per left keypoint, -1 when unmatched) exactly as
// ORB-SLAM3 v1.0's Frame::ComputeStereoMatches does, from the two extractors' last calls (their
// mvImagePyramid and scale factors) and their keypoints and descriptors. mbf is the Frame's
// baseline times fx, fx its focal length (Frame::fx). ORB-SLAM3 reads mb there before the
// Frame sets it; orbgpu uses mbf / fx, the value the Frame stores right after, as its goldens do.
// The Reference backend's extractors match with orbgpu's Reference matcher, the others with the
// Portable one (the same bits). Throws std::invalid_argument for a null extractor, unequal image
// sizes, a non-positive mbf or fx, or inputs that are not the extractors' own output.
void ComputeStereoMatches(ORBextractor* extractorLeft, ORBextractor* extractorRight,
                          const std::vector<cv::KeyPoint>& keysLeft, const cv::Mat& descriptorsLeft,
                          const std::vector<cv::KeyPoint>& keysRight,
                          const cv::Mat& descriptorsRight, float mbf, float fx,
                          std::vector<float>& mvuRight, std::vector<float>& mvDepth);

}  // namespace ORB_SLAM3

#endif  // ORBSTEREO_H
