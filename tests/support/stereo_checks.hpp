#pragma once
// Comparison of stereo matches, value for value (u_right and depth of every left keypoint).
#include <string>

#include <gtest/gtest.h>

#include "orbgpu/features.hpp"

namespace orbgpu::test {

inline void expect_same_matches(const StereoMatches& expected, const StereoMatches& actual, const std::string& what) {
  ASSERT_EQ(expected.u_right.size(), actual.u_right.size()) << what;
  for (size_t i = 0; i < expected.u_right.size(); ++i) {
    ASSERT_EQ(expected.u_right[i], actual.u_right[i]) << what << ": keypoint " << i;
    ASSERT_EQ(expected.depth[i], actual.depth[i]) << what << ": keypoint " << i;
  }
}

}  // namespace orbgpu::test
