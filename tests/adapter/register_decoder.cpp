// Lets the test images load through cv::imread (see support/imgcodecs_decoder.hpp).
#include "support/imgcodecs_decoder.hpp"
