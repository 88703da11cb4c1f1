// The three CSV formats of an EuRoC sequence: camera list, IMU and ground truth.
#include <string>

#include "csv_table.hpp"
#include "orbgpu/io/euroc.hpp"

namespace orbgpu::io {
namespace {

using detail::CsvRow;

// EuRoC timestamps are strictly increasing; anything else means a damaged file.
void require_increasing(const std::filesystem::path& csv, const CsvRow& row,
                        std::int64_t previous, std::int64_t current, bool has_previous) {
  if (has_previous && current <= previous) {
    throw DatasetError(csv, row.line,
                       "timestamp " + std::to_string(current) +
                           " is not greater than the previous one (" + std::to_string(previous) +
                           ")");
  }
}

template <std::size_t N>
std::array<double, N> parse_doubles(const std::filesystem::path& csv, const CsvRow& row,
                                    std::size_t first) {
  std::array<double, N> values{};
  for (std::size_t i = 0; i < N; ++i) values[i] = detail::parse_double(csv, row, first + i);
  return values;
}

}  // namespace

std::vector<ImageFrame> read_camera_csv(const std::filesystem::path& csv,
                                        const std::filesystem::path& image_dir) {
  std::vector<ImageFrame> frames;
  detail::for_each_csv_row(csv, [&](const CsvRow& row) {
    detail::require_fields(csv, row, 2);
    ImageFrame frame;
    frame.timestamp_ns = detail::parse_int64(csv, row, 0);
    if (row.fields[1].empty()) throw DatasetError(csv, row.line, "empty file name");
    frame.path = image_dir / std::string(row.fields[1]);
    frame.csv_line = row.line;
    require_increasing(csv, row, frames.empty() ? 0 : frames.back().timestamp_ns,
                       frame.timestamp_ns, !frames.empty());
    frames.push_back(std::move(frame));
  });
  return frames;
}

std::vector<ImuSample> read_imu_csv(const std::filesystem::path& csv) {
  std::vector<ImuSample> samples;
  detail::for_each_csv_row(csv, [&](const CsvRow& row) {
    detail::require_fields(csv, row, 7);
    ImuSample sample;
    sample.timestamp_ns = detail::parse_int64(csv, row, 0);
    sample.gyro = parse_doubles<3>(csv, row, 1);
    sample.accel = parse_doubles<3>(csv, row, 4);
    require_increasing(csv, row, samples.empty() ? 0 : samples.back().timestamp_ns,
                       sample.timestamp_ns, !samples.empty());
    samples.push_back(sample);
  });
  return samples;
}

std::vector<GroundTruthState> read_ground_truth_csv(const std::filesystem::path& csv) {
  std::vector<GroundTruthState> states;
  detail::for_each_csv_row(csv, [&](const CsvRow& row) {
    detail::require_fields(csv, row, 17);
    GroundTruthState state;
    state.timestamp_ns = detail::parse_int64(csv, row, 0);
    state.position = parse_doubles<3>(csv, row, 1);
    state.orientation = parse_doubles<4>(csv, row, 4);
    state.velocity = parse_doubles<3>(csv, row, 8);
    state.gyro_bias = parse_doubles<3>(csv, row, 11);
    state.accel_bias = parse_doubles<3>(csv, row, 14);
    require_increasing(csv, row, states.empty() ? 0 : states.back().timestamp_ns,
                       state.timestamp_ns, !states.empty());
    states.push_back(state);
  });
  return states;
}

}  // namespace orbgpu::io
