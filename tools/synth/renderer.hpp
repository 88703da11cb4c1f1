#pragma once
// Per-pixel ray casting of a Scene through a pinhole camera.
#include <opencv2/core/mat.hpp>

#include "synth/camera_rig.hpp"
#include "synth/rigid_transform.hpp"
#include "synth/scene.hpp"

namespace orbgpu::synth {

struct RenderedView {
  cv::Mat radiance;  ///< CV_32FC1, roughly 0..255
  cv::Mat depth;     ///< CV_32FC1, camera z of the visible surface, 0 where nothing is hit
};

/// Renders rows [row_begin, row_end) of the view (all rows by default) into `view`,
/// which must be allocated with the camera's size (see allocate_view).
void render_rows(const Scene& scene, const PinholeCamera& camera,
                 const RigidTransform& world_from_camera, int row_begin, int row_end,
                 RenderedView& view);

RenderedView allocate_view(const PinholeCamera& camera);

/// Renders the whole view.
RenderedView render_view(const Scene& scene, const PinholeCamera& camera,
                         const RigidTransform& world_from_camera);

}  // namespace orbgpu::synth
