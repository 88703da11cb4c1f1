#pragma once
// The fuzz harnesses' entry functions, for the corpus replay test (test_corpus_replay.cpp).
#include <cstddef>
#include <cstdint>

namespace orbgpu::fuzz {

int pgm_reader(const std::uint8_t* data, std::size_t size);
int image_loader(const std::uint8_t* data, std::size_t size);
int euroc_csv(const std::uint8_t* data, std::size_t size);
int sensor_yaml(const std::uint8_t* data, std::size_t size);
int orbslam3_settings(const std::uint8_t* data, std::size_t size);
int golden_dump(const std::uint8_t* data, std::size_t size);
int extractor_agreement(const std::uint8_t* data, std::size_t size);
int trajectory_file(const std::uint8_t* data, std::size_t size);
int vocabulary_file(const std::uint8_t* data, std::size_t size);
int map_file(const std::uint8_t* data, std::size_t size);  // where orbgpu_slam is built

}  // namespace orbgpu::fuzz
