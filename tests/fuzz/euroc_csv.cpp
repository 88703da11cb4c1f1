// Fuzzes the EuRoC data.csv readers. The first byte picks the reader: camera list, IMU, ground
// truth, or a whole sequence (cam0 and cam1 lists split at the first NUL byte, then
// stereo_pairs with a tolerance from the next bytes). Every input is read or throws DatasetError;
// what is read keeps the readers' promises (strictly increasing timestamps, paired indices in
// range and within the tolerance).
#include <cstdlib>
#include <limits>

#include "fuzz_support.hpp"
#include "orbgpu/io/euroc.hpp"

namespace orbgpu::fuzz {
namespace {

template <typename Rows>
void check_increasing(const Rows& rows) {
  for (std::size_t i = 1; i < rows.size(); ++i) {
    check(rows[i].timestamp_ns > rows[i - 1].timestamp_ns, "timestamps not strictly increasing");
  }
}

// |a - b| without overflow, for the tolerance check.
std::uint64_t distance(std::int64_t a, std::int64_t b) {
  return a > b ? static_cast<std::uint64_t>(a) - static_cast<std::uint64_t>(b)
               : static_cast<std::uint64_t>(b) - static_cast<std::uint64_t>(a);
}

void read_sequence(ByteReader& in) {
  std::int64_t tolerance = 0;
  for (int i = 0; i < 8; ++i) tolerance = (tolerance << 8) | in.byte();
  tolerance &= std::numeric_limits<std::int64_t>::max();
  if (in.byte() & 1) tolerance %= 1000;  // mostly small tolerances, sometimes huge ones
  const std::string_view rest = in.rest();
  const std::size_t split = rest.find('\0');
  const std::filesystem::path root = ScratchDir::path() / "sequence";
  ScratchDir::write("sequence/mav0/cam0/data.csv", rest.substr(0, split));
  std::error_code ignored;
  std::filesystem::remove_all(root / "mav0" / "cam1", ignored);
  if (split != std::string_view::npos) {
    ScratchDir::write("sequence/mav0/cam1/data.csv", rest.substr(split + 1));
  }
  const io::EurocSequence sequence(root);
  check_increasing(sequence.frames(0));
  check(sequence.has_stereo() == (split != std::string_view::npos && !sequence.frames(1).empty()),
        "has_stereo disagrees with the cam1 list");
  const std::vector<io::StereoFrame> pairs = sequence.stereo_pairs(tolerance);
  if (!sequence.has_stereo()) {
    check(pairs.empty(), "stereo pairs of a monocular sequence");
    return;
  }
  const auto& left = sequence.frames(0);
  const auto& right = sequence.frames(1);
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    const io::StereoFrame& p = pairs[i];
    check(p.left_index < left.size() && p.right_index < right.size(), "pair index out of range");
    check(p.timestamp_ns == left[p.left_index].timestamp_ns, "pair timestamp is not the left one");
    check(distance(left[p.left_index].timestamp_ns, right[p.right_index].timestamp_ns) <=
              static_cast<std::uint64_t>(tolerance),
          "pair outside the tolerance");
    if (i > 0) {
      check(p.left_index > pairs[i - 1].left_index && p.right_index > pairs[i - 1].right_index,
            "pairs not in order or an image used twice");
    }
  }
}

}  // namespace

int euroc_csv(const std::uint8_t* data, std::size_t size) {
  ByteReader in(data, size);
  const int mode = in.byte() % 4;
  try {
    if (mode == 3) {
      read_sequence(in);
      return 0;
    }
    const std::filesystem::path csv = ScratchDir::write("data.csv", in.rest());
    if (mode == 0) {
      const std::vector<io::ImageFrame> frames = io::read_camera_csv(csv, "images");
      check_increasing(frames);
      for (const io::ImageFrame& f : frames) {
        check(f.csv_line >= 1, "camera frame without its CSV line");
        check(!f.path.empty(), "camera frame without an image path");
      }
    } else if (mode == 1) {
      check_increasing(io::read_imu_csv(csv));
    } else {
      check_increasing(io::read_ground_truth_csv(csv));
    }
  } catch (const io::DatasetError&) {
  }
  return 0;
}

}  // namespace orbgpu::fuzz

ORBGPU_FUZZ_ENTRY(euroc_csv)
