// Fuzzes the EuRoC sensor.yaml readers (read_camera_yaml, read_imu_yaml; the first byte picks
// one). Every input is read or throws DatasetError; a camera calibration read has a positive
// resolution and every T_BS has 16 entries.
#include "fuzz_support.hpp"
#include "orbgpu/io/euroc.hpp"

namespace orbgpu::fuzz {

int sensor_yaml(const std::uint8_t* data, std::size_t size) {
  ByteReader in(data, size);
  const bool camera = (in.byte() & 1) == 0;
  const std::filesystem::path file = ScratchDir::write("sensor.yaml", in.rest());
  try {
    if (camera) {
      const io::CameraCalibration c = io::read_camera_yaml(file);
      check(c.width > 0 && c.height > 0, "camera calibration with a non-positive resolution");
    } else {
      (void)io::read_imu_yaml(file);
    }
  } catch (const io::DatasetError&) {
  }
  return 0;
}

}  // namespace orbgpu::fuzz

ORBGPU_FUZZ_ENTRY(sensor_yaml)
