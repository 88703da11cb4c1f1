#include "orbgpu/stereo_dump.hpp"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "../common/text_io.hpp"

namespace orbgpu {
namespace {

using detail::format_float9;

[[noreturn]] void fail(const std::string& name, int line, const std::string& what) {
  detail::fail_at_line(name, line, what);
}

// Reads "key=value" with the expected key from the header stream.
std::string header_field(std::istringstream& header, const char* key, const std::string& name) {
  std::string token;
  if (!(header >> token) || token.rfind(std::string(key) + "=", 0) != 0)
    fail(name, 1, std::string("header lacks ") + key + "=");
  return token.substr(std::string(key).size() + 1);
}

int to_int(const std::string& s, const std::string& name, int line) {
  char* end = nullptr;
  const long v = std::strtol(s.c_str(), &end, 10);
  if (s.empty() || *end != '\0' || v < 0 || v > 100000000) fail(name, line, "bad integer '" + s + "'");
  return static_cast<int>(v);
}

float to_float(const std::string& s, const std::string& name, int line) {
  char* end = nullptr;
  const float v = std::strtof(s.c_str(), &end);
  if (s.empty() || *end != '\0') fail(name, line, "bad number '" + s + "'");
  return v;
}

}  // namespace

std::string format_stereo_dump(const StereoFeatures& pair, cv::Size image_size,
                               const StereoCalibration& calibration) {
  const StereoMatches& m = pair.matches;
  const size_t n = pair.left.keypoints.size();
  if (m.u_right.size() != m.depth.size() || (n > 0 && m.u_right.size() != n))
    throw std::invalid_argument("format_stereo_dump: one match entry per left keypoint expected");
  int matched = 0;
  for (float u : m.u_right) matched += u != -1.0f;
  std::string out = "# nLeft=" + std::to_string(n) +
                    " nRight=" + std::to_string(pair.right.keypoints.size()) +
                    " matched=" + std::to_string(matched) + " w=" + std::to_string(image_size.width) +
                    " h=" + std::to_string(image_size.height) + " fx=" + format_float9(calibration.fx) +
                    " bf=" + format_float9(calibration.bf) + "\n";
  for (size_t i = 0; i < m.u_right.size(); ++i)
    out += std::to_string(i) + '\t' + format_float9(m.u_right[i]) + '\t' + format_float9(m.depth[i]) + '\n';
  return out;
}

void write_stereo_dump(const std::string& path, const StereoFeatures& pair, cv::Size image_size,
                       const StereoCalibration& calibration) {
  const std::string text = format_stereo_dump(pair, image_size, calibration);
  std::ofstream os(path, std::ios::binary);
  if (!os) throw std::runtime_error("cannot write " + path);
  os << text;
  if (!os.flush()) throw std::runtime_error("error writing " + path);
}

StereoDump parse_stereo_dump(std::istream& in, const std::string& name) {
  std::string line;
  if (!std::getline(in, line)) fail(name, 1, "empty file");
  std::istringstream header(line);
  std::string hash;
  header >> hash;
  if (hash != "#") fail(name, 1, "expected a header line starting with '#'");
  StereoDump d;
  d.left_count = to_int(header_field(header, "nLeft", name), name, 1);
  d.right_count = to_int(header_field(header, "nRight", name), name, 1);
  d.matched = to_int(header_field(header, "matched", name), name, 1);
  d.image_size.width = to_int(header_field(header, "w", name), name, 1);
  d.image_size.height = to_int(header_field(header, "h", name), name, 1);
  d.calibration.fx = to_float(header_field(header, "fx", name), name, 1);
  d.calibration.bf = to_float(header_field(header, "bf", name), name, 1);
  int line_no = 1, matched = 0;
  while (std::getline(in, line)) {
    ++line_no;
    std::istringstream fields(line);
    std::string index, u, depth, extra;
    if (!(fields >> index >> u >> depth) || (fields >> extra))
      fail(name, line_no, "expected 'index uRight depth'");
    if (to_int(index, name, line_no) != static_cast<int>(d.matches.u_right.size()))
      fail(name, line_no, "index out of sequence");
    d.matches.u_right.push_back(to_float(u, name, line_no));
    d.matches.depth.push_back(to_float(depth, name, line_no));
    matched += d.matches.u_right.back() != -1.0f;
  }
  if (static_cast<int>(d.matches.u_right.size()) != d.left_count)
    fail(name, line_no, "header says nLeft=" + std::to_string(d.left_count) + " but the file has " +
                            std::to_string(d.matches.u_right.size()) + " lines");
  if (matched != d.matched)
    fail(name, 1, "header says matched=" + std::to_string(d.matched) + " but " +
                      std::to_string(matched) + " lines are matched");
  return d;
}

StereoDump read_stereo_dump(const std::string& path) {
  std::ifstream is(path, std::ios::binary);
  if (!is) throw std::runtime_error("cannot open " + path);
  return parse_stereo_dump(is, path);
}

}  // namespace orbgpu
