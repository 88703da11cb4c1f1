#pragma once
// Map files: the active map (keyframes with their features, map points, the spanning tree) and
// the camera it was made with, for reuse in a later run (docs/slam.md, "Map reuse").
//
// Layout, little-endian: the magic "ORBGPUMP", u32 format version, u32 section count, u64
// payload length, u64 FNV-1a 64 of the payload; the payload is a sequence of sections
// (u32 tag, u64 length, contents). Keyframe and point ids are renumbered 0..n-1 in id order on
// save, so a loaded map's ids are those of a fresh map (and a loaded map saves byte-identically).
// Version 2 adds an optional fourth section, the stereo-inertial state (InertialMapState);
// version 3 writes it with a fifth, the IMU chain: each keyframe's previous keyframe in time and
// the IMU preintegrated from it (steps, deltas, Jacobians, covariance), so that inertial local BA
// and the refinements use loaded keyframes as live ones. Version-1 files (three sections) and
// version-2 files (the fourth without the chain) still load.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "orbgpu/slam/frame_context.hpp"
#include "orbgpu/slam/map.hpp"

namespace orbgpu::slam {

inline constexpr std::uint32_t kMapFormatVersion = 3;

// A map file that cannot be read or written; the message names the file and what is wrong.
class MapFileError : public std::runtime_error {
 public:
  MapFileError(const std::filesystem::path& file, const std::string& reason);
  const std::filesystem::path& file() const noexcept { return file_; }

 private:
  std::filesystem::path file_;
};

// What a stereo-inertial run needs besides the keyframes' navigation states (velocities, biases,
// body poses, which every map file holds) to go on inertially in a loaded map: whether the IMU
// was initialized (then the map's world is the gravity-aligned one, z up, and the navigation
// states are estimates), how far the initialization's refinements got, and the bias estimate.
struct InertialMapState {
  bool imu_initialized = false;
  int refinements = 0;                 // 0-2: ORB-SLAM3's two refinements after the initialization
  std::int64_t initialized_at_ns = 0;  // the keyframe time of the initialization
  ImuBias bias;                        // the tracker's estimate at the save
};

struct MapFileSummary {
  std::size_t keyframes = 0, points = 0;
  std::uintmax_t bytes = 0;
  // Loaded: the file's stereo-inertial state (none in a stereo map or a version-1 file).
  std::optional<InertialMapState> inertial;
};

// Writes the map's active keyframes and points (bad ones are left out) to a temporary file
// beside `file` (`file` + ".partial") and renames it over `file`, so a failed save leaves an
// existing file as it was. The caller holds the map's mutex (or owns the map alone). `inertial`:
// a stereo-inertial run's state, written as the fourth section with the keyframes' IMU chain as
// the fifth (std::invalid_argument for a bias that is not finite or refinements outside 0-2).
MapFileSummary save_map(const Map& map, const FrameContext& context, const std::filesystem::path& file,
                        const std::optional<InertialMapState>& inertial = std::nullopt);

// Reads `file` into `map`, which must be empty (std::invalid_argument otherwise); the loaded
// keyframes share `context`, whose camera and scale pyramid must be those the map was made with.
// Covisibility is recomputed; bags of words are not (the caller's vocabulary does that). Throws
// MapFileError for a missing, truncated, foreign, corrupt or newer-version file and for another
// calibration; the map is left empty then. The summary carries the stereo-inertial state where
// the file has one.
MapFileSummary load_map(const std::filesystem::path& file, std::shared_ptr<const FrameContext> context, Map& map);

}  // namespace orbgpu::slam
