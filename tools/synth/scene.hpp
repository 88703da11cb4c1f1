#pragma once
// The synthetic world: textured rectangles (room walls, floor, ceiling, boxes) and a light.
#include <cstdint>
#include <filesystem>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "synth/texture.hpp"

namespace orbgpu::synth {

/// One texture placement on a panel of a quad.
struct Panel {
  int texture = 0;
  double offset_u = 0, offset_v = 0;  ///< texel offset, so repeated textures do not line up
  double albedo = 1.0;
};

/// A rectangle origin + [0, size_u] * axis_u + [0, size_v] * axis_v, split into a grid of
/// panels_u x panels_v panels that each carry their own texture.
struct SurfaceQuad {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis_u = Eigen::Vector3d::UnitX();  ///< unit length
  Eigen::Vector3d axis_v = Eigen::Vector3d::UnitY();  ///< unit length, orthogonal to axis_u
  double size_u = 1, size_v = 1;                      ///< metres
  double texels_per_meter = 256;
  int panels_u = 1, panels_v = 1;
  std::vector<Panel> panels;  ///< row-major, panels_u * panels_v entries

  Eigen::Vector3d normal() const { return axis_u.cross(axis_v); }
};

struct Scene {
  std::vector<Texture> textures;
  std::vector<SurfaceQuad> quads;
  Eigen::Vector3d light_position = Eigen::Vector3d(0, 0, 2.8);
  double ambient = 0.45;  ///< fraction of light that does not depend on the lamp
};

/// Axis-aligned box of the room interior; trajectories keep well inside it.
struct RoomBounds {
  Eigen::Vector3d min{-4.0, -3.0, 0.0};
  Eigen::Vector3d max{4.0, 3.0, 3.0};
};

/// A room with textured walls, floor and ceiling plus boxes along the walls.
/// Photo textures come from `texture_dir` (see texture.hpp); procedural textures are
/// always added, so the scene also works without photos.
Scene make_room_scene(std::uint64_t seed, const std::filesystem::path& texture_dir);

}  // namespace orbgpu::synth
