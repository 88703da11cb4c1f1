#include "input_checks.hpp"

#include <stdexcept>
#include <string>

namespace orbgpu {

void check_input_image(const cv::Mat& image, const char* what) {
  const std::string name = std::string("orbgpu: ") + what;
  if (image.empty()) throw std::invalid_argument(name + " is empty");
  if (image.type() != CV_8UC1)
    throw std::invalid_argument(name + " must be 8-bit single-channel (CV_8UC1), got " +
                                cv::typeToString(image.type()));
  if (image.dims != 2) throw std::invalid_argument(name + " must be two-dimensional");
  if (image.cols < kMinImageSide || image.rows < kMinImageSide)
    throw std::invalid_argument(name + " is " + std::to_string(image.cols) + "x" +
                                std::to_string(image.rows) + "; ORB needs at least " +
                                std::to_string(kMinImageSide) + "x" +
                                std::to_string(kMinImageSide) +
                                " pixels (a 16-pixel border around one 35-pixel cell)");
  if (image.cols > kMaxImageSide || image.rows > kMaxImageSide)
    throw std::invalid_argument(name + " is " + std::to_string(image.cols) + "x" +
                                std::to_string(image.rows) + "; the largest supported side is " +
                                std::to_string(kMaxImageSide));
}

void check_stereo_input(const cv::Mat& left, const cv::Mat& right,
                        const StereoCalibration& calibration) {
  check_input_image(left, "left image");
  check_input_image(right, "right image");
  calibration.validate();
  if (left.size() != right.size())
    throw std::invalid_argument("orbgpu: the left image is " + std::to_string(left.cols) + "x" +
                                std::to_string(left.rows) + " but the right image is " +
                                std::to_string(right.cols) + "x" + std::to_string(right.rows) +
                                "; stereo matching needs a rectified pair of equal sizes");
}

}  // namespace orbgpu
