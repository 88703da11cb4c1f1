#pragma once
// Writes the text files of an EuRoC/ASL sequence (data.csv and sensor.yaml files).
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "synth/camera_rig.hpp"
#include "synth/imu_simulator.hpp"

namespace orbgpu::synth {

/// Shortest text that reads back to exactly `value`.
std::string format_number(double value);

/// Image names are "<timestamp>.png" in the directory "data" next to the CSV.
void write_camera_csv(const std::filesystem::path& file,
                      const std::vector<std::int64_t>& timestamps);
void write_imu_csv(const std::filesystem::path& file, const std::vector<ImuMeasurement>& imu);
void write_ground_truth_csv(const std::filesystem::path& file,
                            const std::vector<GroundTruthSample>& states);

void write_camera_yaml(const std::filesystem::path& file, const PinholeCamera& camera,
                       const RigidTransform& body_from_camera, double rate_hz,
                       const std::string& comment);
void write_imu_yaml(const std::filesystem::path& file, const ImuNoiseModel& noise,
                    double rate_hz);
void write_ground_truth_yaml(const std::filesystem::path& file);
void write_body_yaml(const std::filesystem::path& file);

}  // namespace orbgpu::synth
