#include "synth/scene.hpp"

#include <algorithm>
#include <cmath>

#include "synth/random.hpp"

namespace orbgpu::synth {
namespace {

using Eigen::Vector3d;

class SceneBuilder {
 public:
  SceneBuilder(Scene& scene, Random& random) : scene_(scene), random_(random) {}

  // A quad with panels of about `panel_size` metres, textures drawn at random.
  void add_quad(const Vector3d& origin, const Vector3d& u, const Vector3d& v, double panel_size,
                double texels_per_meter) {
    SurfaceQuad quad;
    quad.origin = origin;
    quad.size_u = u.norm();
    quad.size_v = v.norm();
    quad.axis_u = u / quad.size_u;
    quad.axis_v = v / quad.size_v;
    quad.texels_per_meter = texels_per_meter;
    quad.panels_u = std::max(1, static_cast<int>(std::lround(quad.size_u / panel_size)));
    quad.panels_v = std::max(1, static_cast<int>(std::lround(quad.size_v / panel_size)));
    const int texture_count = static_cast<int>(scene_.textures.size());
    for (int i = 0; i < quad.panels_u * quad.panels_v; ++i) {
      Panel panel;
      panel.texture = static_cast<int>(random_.next_u64() % static_cast<std::uint64_t>(texture_count));
      panel.offset_u = random_.uniform(0, scene_.textures[panel.texture].width());
      panel.offset_v = random_.uniform(0, scene_.textures[panel.texture].height());
      panel.albedo = random_.uniform(0.75, 1.1);
      quad.panels.push_back(panel);
    }
    scene_.quads.push_back(quad);
  }

  // Four sides and the top of a box standing on the floor.
  void add_box(const Vector3d& centre, const Vector3d& size) {
    const Vector3d lo = centre - size / 2;
    const Vector3d x(size.x(), 0, 0), y(0, size.y(), 0), z(0, 0, size.z());
    constexpr double kPanel = 0.8, kDensity = 400;
    add_quad(lo, y, z, kPanel, kDensity);           // -x face
    add_quad(lo + x + y, -y, z, kPanel, kDensity);  // +x face
    add_quad(lo + x, -x, z, kPanel, kDensity);      // -y face
    add_quad(lo + y, x, z, kPanel, kDensity);       // +y face
    add_quad(lo + z, x, y, kPanel, kDensity);       // top
  }

 private:
  Scene& scene_;
  Random& random_;
};

}  // namespace

Scene make_room_scene(std::uint64_t seed, const std::filesystem::path& texture_dir) {
  Scene scene;
  Random random = Random::stream(seed, 0x7363656eu);
  for (const cv::Mat& photo : load_photo_textures(texture_dir)) scene.textures.emplace_back(photo);
  for (int i = 0; i < 4; ++i) scene.textures.emplace_back(make_mondrian_texture(512, random));
  for (int i = 0; i < 2; ++i) {
    scene.textures.emplace_back(make_checker_texture(512, 6 + 2 * i, random));
  }

  const RoomBounds room;
  const Vector3d extent = room.max - room.min;
  const Vector3d ex(extent.x(), 0, 0), ey(0, extent.y(), 0), ez(0, 0, extent.z());
  const Vector3d& o = room.min;
  SceneBuilder builder(scene, random);
  // axis_v points up on the walls, so that photos stand upright.
  constexpr double kWallPanel = 1.5, kWallDensity = 300;
  builder.add_quad(o, ex, ey, 2.0, 220);                                   // floor
  builder.add_quad(o + ez + ey, ex, -ey, 2.0, 220);                        // ceiling
  builder.add_quad(o + ex, ey, ez, kWallPanel, kWallDensity);              // x = max
  builder.add_quad(o + ey, -ey, ez, kWallPanel, kWallDensity);             // x = min
  builder.add_quad(o, ex, ez, kWallPanel, kWallDensity);                   // y = min
  builder.add_quad(o + ex + ey, -ex, ez, kWallPanel, kWallDensity);        // y = max

  // Boxes along the walls, outside the region the trajectories fly through.
  builder.add_box({3.3 - random.uniform(0, 0.3), random.uniform(-1.5, 1.5), 0.35},
                  {0.9, 0.9, 0.7});
  builder.add_box({-3.3 + random.uniform(0, 0.3), random.uniform(-1.5, 1.5), 0.5},
                  {0.8, 1.2, 1.0});
  builder.add_box({random.uniform(-2.5, 0.0), 2.4 - random.uniform(0, 0.2), 0.3},
                  {1.2, 0.7, 0.6});
  builder.add_box({random.uniform(0.0, 2.5), -2.4 + random.uniform(0, 0.2), 0.45},
                  {1.0, 0.8, 0.9});
  return scene;
}

}  // namespace orbgpu::synth
