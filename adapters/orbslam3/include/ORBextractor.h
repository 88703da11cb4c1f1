/**
 * ORB-SLAM3's ORBextractor interface, backed by orbgpu (bit-exact with ORB-SLAM3's CPU
 * extractor). A drop-in replacement for ORB-SLAM3's include/ORBextractor.h: see
 * adapters/orbslam3/README.md.
 *
 * Kept to C++11 and free of orbgpu and CUDA headers, because ORB-SLAM3 compiles its sources
 * with -std=c++11.
 */
#ifndef ORBEXTRACTOR_H
#define ORBEXTRACTOR_H

#include <list>
#include <memory>
#include <vector>

// The same includes as ORB-SLAM3's header, since its other sources rely on them transitively.
#include <opencv2/opencv.hpp>

namespace orbgpu {
class Extractor;
}

namespace ORB_SLAM3 {

// Which orbgpu backend runs the extraction. Auto: $ORBGPU_BACKEND when set, else Cuda when a
// CUDA device is usable, else Reference.
enum class ORBextractorBackend { Auto, Reference, Portable, Cuda };

// How the rotated BRIEF offsets are rounded, to match the ORB-SLAM3 build you compare with.
// Auto: $ORBGPU_FUSED_OFFSETS=1 selects Fused, otherwise Separate.
enum class ORBextractorOffsets {
  Auto,
  Separate,  // ORB-SLAM3 built without FMA contraction (orbgpu's default, the golden dumps)
  Fused,     // ORB-SLAM3's default Release build: -O3 -march=native on an FMA-capable CPU
};

struct ORBextractorOptions {
  ORBextractorBackend backend = ORBextractorBackend::Auto;
  ORBextractorOffsets offsets = ORBextractorOffsets::Auto;
};

class ORBextractor {
 public:
  enum { HARRIS_SCORE = 0, FAST_SCORE = 1 };

  // Options set in code take precedence over the environment variables. Throws
  // std::invalid_argument for bad settings or environment values, std::runtime_error when the
  // Cuda backend is forced but unavailable.
  ORBextractor(int nfeatures, float scaleFactor, int nlevels, int iniThFAST, int minThFAST,
               const ORBextractorOptions& options = ORBextractorOptions());
  ORBextractor(int nfeatures, float scaleFactor, int nlevels, int iniThFAST, int minThFAST,
               ORBextractorBackend backend);
  ~ORBextractor();
  ORBextractor(ORBextractor&&) noexcept;
  ORBextractor& operator=(ORBextractor&&) noexcept;

  // Extracts from an 8-bit single-channel image; the mask is ignored, as in ORB-SLAM3.
  // Keypoints with vLappingArea[0] <= x <= vLappingArea[1] go last, in reverse order; the
  // return value is the number of the others. An empty image returns -1 and changes nothing.
  // An 8-bit image smaller than 67x67 (no full FAST cell fits) returns 0 with no keypoints,
  // released descriptors and empty pyramid levels, as ORB-SLAM3 returns no keypoints there.
  int operator()(cv::InputArray _image, cv::InputArray _mask,
                 std::vector<cv::KeyPoint>& _keypoints, cv::OutputArray _descriptors,
                 std::vector<int>& vLappingArea);

  int inline GetLevels() { return nlevels; }
  float inline GetScaleFactor() { return static_cast<float>(scaleFactor); }
  std::vector<float> inline GetScaleFactors() { return mvScaleFactor; }
  std::vector<float> inline GetInverseScaleFactors() { return mvInvScaleFactor; }
  std::vector<float> inline GetScaleSigmaSquares() { return mvLevelSigma2; }
  std::vector<float> inline GetInverseScaleSigmaSquares() { return mvInvLevelSigma2; }

  // orbgpu extensions: the resolved choices (never Auto).
  ORBextractorBackend GetBackend() const { return mBackend; }
  ORBextractorOffsets GetOffsets() const { return mOffsets; }

  // The level images of the last call: interior views of buffers padded by 19 pixels per side
  // (reflect-101), as ORB-SLAM3's. The buffers are reused by the next call.
  std::vector<cv::Mat> mvImagePyramid;

 protected:
  int nfeatures;
  double scaleFactor;
  int nlevels;
  int iniThFAST;
  int minThFAST;

  std::vector<int> mnFeaturesPerLevel;
  std::vector<float> mvScaleFactor;
  std::vector<float> mvInvScaleFactor;
  std::vector<float> mvLevelSigma2;
  std::vector<float> mvInvLevelSigma2;

 private:
  ORBextractorBackend mBackend;
  ORBextractorOffsets mOffsets;
  std::unique_ptr<orbgpu::Extractor> mpExtractor;
};

}  // namespace ORB_SLAM3

#endif  // ORBEXTRACTOR_H
