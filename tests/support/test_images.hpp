#pragma once
// Locating and loading the opencv-doc sample images the golden dumps were made from.
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace orbgpu::test {

// ORBGPU_TEST_IMAGE_DIR from the environment, else the configured opencv-doc folder.
std::string image_dir();
// Loads <dir>/<name>.pgm when present (binary P5, written by tools/orbgpu-pgm-pack), else
// <dir>/<name>.jpg or .png with cv::imread(IMREAD_GRAYSCALE) if this binary can decode them.
// Returns an empty Mat when none is found.
cv::Mat load_image(const std::string& name);
// The same lookup in another folder.
cv::Mat load_image_from(const std::string& dir, const std::string& name);

// Registered by binaries that link opencv_imgcodecs (see test_images_imgcodecs.cpp).
using ImageDecoder = cv::Mat (*)(const std::string& path);
void set_image_decoder(ImageDecoder decoder);

}  // namespace orbgpu::test
