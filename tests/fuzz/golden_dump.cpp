// Fuzzes orbgpu::parse_dump (the golden-dump reader). Every input is parsed or throws
// std::runtime_error; what is parsed survives format_dump -> parse_dump -> format_dump
// unchanged.
#include <sstream>

#include "fuzz_support.hpp"
#include "orbgpu/dump.hpp"

namespace orbgpu::fuzz {

int golden_dump(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  Dump dump;
  try {
    dump = parse_dump(in, "fuzz input");
  } catch (const std::runtime_error&) {
    return 0;
  }
  const std::size_t n = dump.features.keypoints.size();
  check(n == 0 ? dump.features.descriptors.empty()
               : dump.features.descriptors.rows == static_cast<int>(n) &&
                     dump.features.descriptors.cols == 32 &&
                     dump.features.descriptors.type() == CV_8U,
        "descriptors do not match the keypoints");
  const std::string once = format_dump(dump.features, dump.image_size);
  std::istringstream again(once);
  const Dump reparsed = parse_dump(again, "formatted fuzz input");
  check(format_dump(reparsed.features, reparsed.image_size) == once,
        "format_dump of a parsed dump does not parse back to itself");
  return 0;
}

}  // namespace orbgpu::fuzz

ORBGPU_FUZZ_ENTRY(golden_dump)
