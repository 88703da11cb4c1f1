#include "orbgpu/dump.hpp"

#include <charconv>
#include <cinttypes>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <vector>

#include "text_io.hpp"

namespace orbgpu {
namespace {

using detail::fail_at_line;
using detail::format_float9;

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

// Reads "<key>=<int>" at the front of `text` (after spaces); false if absent or out of int's
// range (sscanf's %d is undefined there).
bool take_field(std::string_view& text, std::string_view key, int& value) {
  while (!text.empty() && text.front() == ' ') text.remove_prefix(1);
  if (text.substr(0, key.size()) != key) return false;
  text.remove_prefix(key.size());
  const auto [end, status] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (status != std::errc() || end == text.data()) return false;
  text.remove_prefix(static_cast<std::size_t>(end - text.data()));
  return true;
}

// "# n=<n> monoIndex=<m> w=<cols> h=<rows>", anything after the last number ignored (as the
// sscanf this replaces did).
bool parse_header(std::string_view text, int& n, int& mono, cv::Size& size) {
  if (text.substr(0, 1) != "#") return false;
  text.remove_prefix(1);
  return take_field(text, "n=", n) && take_field(text, "monoIndex=", mono) &&
         take_field(text, "w=", size.width) && take_field(text, "h=", size.height);
}

}  // namespace

std::string format_dump(const Features& f, cv::Size image_size) {
  const int n = static_cast<int>(f.keypoints.size());
  if (n > 0 && (f.descriptors.rows != n || f.descriptors.cols != 32 ||
                f.descriptors.type() != CV_8U))
    throw std::invalid_argument("format_dump: descriptors must be n x 32 CV_8U");
  std::string out = "# n=" + std::to_string(n) + " monoIndex=" + std::to_string(f.mono_count) +
                    " w=" + std::to_string(image_size.width) +
                    " h=" + std::to_string(image_size.height) + "\n";
  static const char* digits = "0123456789abcdef";
  for (int i = 0; i < n; ++i) {
    const cv::KeyPoint& k = f.keypoints[i];
    out += std::to_string(i) + '\t' + format_float9(k.pt.x) + '\t' + format_float9(k.pt.y) + '\t' +
           format_float9(k.size) + '\t' + format_float9(k.angle) + '\t' + format_float9(k.response) +
           '\t' + std::to_string(k.octave) + '\t';
    const std::uint8_t* d = f.descriptors.ptr<std::uint8_t>(i);
    for (int b = 0; b < 32; ++b) {
      out += digits[d[b] >> 4];
      out += digits[d[b] & 15];
    }
    out += '\n';
  }
  return out;
}

void write_dump(const std::string& path, const Features& features, cv::Size image_size) {
  std::ofstream os(path, std::ios::binary);
  if (!os) throw std::runtime_error("cannot write dump '" + path + "'");
  os << format_dump(features, image_size);
  if (!os) throw std::runtime_error("error writing dump '" + path + "'");
}

Dump parse_dump(std::istream& in, const std::string& name) {
  std::string line;
  if (!std::getline(in, line)) fail_at_line(name, 1, "empty file, expected '# n=... monoIndex=...'");
  Dump d;
  int n = 0;
  if (!parse_header(line, n, d.features.mono_count, d.image_size) || n < 0)
    fail_at_line(name, 1, "bad header '" + line + "'");
  // Storage grows with the lines actually read: a header's count alone allocates nothing.
  std::vector<std::uint8_t> descriptor_bytes;
  for (int i = 0; i < n; ++i) {
    const int lineno = i + 2;
    if (!std::getline(in, line)) fail_at_line(name, lineno, "file ends after " + std::to_string(i) + " of " + std::to_string(n) + " keypoints");
    std::istringstream ls(line);
    int index = -1, octave = 0;
    float x, y, size, angle, response;
    std::string hex;
    if (!(ls >> index >> x >> y >> size >> angle >> response >> octave >> hex) || index != i ||
        hex.size() != 64)
      fail_at_line(name, lineno, "malformed keypoint line");
    cv::KeyPoint k(x, y, size, angle, response, octave, -1);
    d.features.keypoints.push_back(k);
    for (int b = 0; b < 32; ++b) {
      const int hi = hex_digit(hex[2 * b]), lo = hex_digit(hex[2 * b + 1]);
      if (hi < 0 || lo < 0) fail_at_line(name, lineno, "bad descriptor hex");
      descriptor_bytes.push_back(static_cast<std::uint8_t>(hi * 16 + lo));
    }
  }
  if (n > 0) cv::Mat(n, 32, CV_8U, descriptor_bytes.data()).copyTo(d.features.descriptors);
  return d;
}

Dump read_dump(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open dump '" + path + "'");
  return parse_dump(in, path);
}

}  // namespace orbgpu
