#pragma once
// Small pieces shared by orbgpu's text formats and settings readers.
#include <cstdio>
#include <stdexcept>
#include <string>

#include <opencv2/core.hpp>

namespace orbgpu::detail {

// %.9g: the shortest form that reads back as the same binary32 value.
inline std::string format_float9(float v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", static_cast<double>(v));
  return buf;
}

// A malformed line of a text file: "<name>:<line>: <what>".
[[noreturn]] inline void fail_at_line(const std::string& name, int line, const std::string& what) {
  throw std::runtime_error(name + ":" + std::to_string(line) + ": " + what);
}

// Opens an ORB-SLAM3 settings file; throws std::runtime_error naming it when that fails.
inline cv::FileStorage open_orbslam3_settings(const std::string& path) {
  cv::FileStorage fs;
  try {
    fs.open(path, cv::FileStorage::READ);
  } catch (const cv::Exception& e) {
    throw std::runtime_error("cannot parse ORB-SLAM3 settings '" + path + "': " + e.what());
  }
  if (!fs.isOpened()) throw std::runtime_error("cannot open ORB-SLAM3 settings '" + path + "'");
  // A lookup walks the file's documents until one has the key, and OpenCV asserts (throws
  // cv::Exception) on a document that is not a map. Looking up a key no file has walks them all
  // once here, so that later lookups cannot throw that (found by fuzzing).
  try {
    (void)fs["\x01orbgpu: a key no settings file has"];
  } catch (const cv::Exception&) {
    throw std::runtime_error("cannot parse ORB-SLAM3 settings '" + path +
                             "': its top level is not a map of settings");
  }
  return fs;
}

}  // namespace orbgpu::detail
