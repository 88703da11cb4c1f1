#pragma once
// Synthetic frames, keyframes and maps for the SLAM unit tests.
#include <memory>
#include <random>
#include <vector>

#include <opencv2/core.hpp>

#include "orbgpu/extractor_config.hpp"
#include "orbgpu/slam/frame.hpp"
#include "orbgpu/slam/frame_features.hpp"
#include "orbgpu/slam/rigid.hpp"

namespace orbgpu::slam::testing {

inline std::shared_ptr<const FrameContext> make_context() {
  FrameContext c;
  c.camera = StereoCamera{458.0, 458.0, 367.0, 248.0, 458.0 * 0.11, 752, 480};
  c.scales = ScaleTables::compute(ExtractorConfig{});
  c.th_depth = 35 * c.camera.baseline();
  return std::make_shared<const FrameContext>(c);
}

inline cv::Mat random_descriptor(std::mt19937& rng) {
  cv::Mat d(1, 32, CV_8U);
  std::uniform_int_distribution<int> byte(0, 255);
  for (int i = 0; i < 32; ++i) d.at<unsigned char>(0, i) = static_cast<unsigned char>(byte(rng));
  return d;
}

// `d` with `bits` bits flipped (distinct positions).
inline cv::Mat flip_bits(const cv::Mat& d, int bits, std::mt19937& rng) {
  cv::Mat out = d.clone();
  std::vector<int> pos(256);
  for (int i = 0; i < 256; ++i) pos[static_cast<std::size_t>(i)] = i;
  std::shuffle(pos.begin(), pos.end(), rng);
  for (int b = 0; b < bits; ++b) out.at<unsigned char>(0, pos[static_cast<std::size_t>(b)] / 8) ^= static_cast<unsigned char>(1u << (pos[static_cast<std::size_t>(b)] % 8));
  return out;
}

// Random points in front of the identity camera, 2..8 m deep, inside the image.
inline std::vector<Eigen::Vector3d> random_scene(int n, std::mt19937& rng, const StereoCamera& cam) {
  std::uniform_real_distribution<double> u(40, cam.width - 40.0), v(40, cam.height - 40.0), z(2, 8);
  std::vector<Eigen::Vector3d> out;
  for (int i = 0; i < n; ++i) out.push_back(cam.unproject(u(rng), v(rng), z(rng)));
  return out;
}

struct ObservedPoint {
  Eigen::Vector3d position;
  cv::Mat descriptor;
  int octave = 0;
  float angle = 0;
};

// The features of a camera at T_cw seeing `points` (those in front and inside the image):
// exact projections plus pixel noise; stereo match for points nearer than `stereo_limit`.
// `index_of[i]` is the keypoint of point i, -1 when not seen.
inline std::shared_ptr<const FrameFeatures> observe(const std::vector<ObservedPoint>& points, const Rigid3& T_cw,
                                                    const FrameContext& ctx, double noise_px, std::mt19937& rng,
                                                    std::vector<int>& index_of, double stereo_limit = 1e9) {
  auto f = std::make_shared<FrameFeatures>();
  std::normal_distribution<double> noise(0, noise_px);
  index_of.assign(points.size(), -1);
  std::vector<cv::Mat> rows;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector3d pc = T_cw * points[i].position;
    if (pc.z() <= 0.1) continue;
    const Eigen::Vector2d uv = ctx.camera.project(pc);
    const double s = ctx.scales.scale_factors[static_cast<std::size_t>(points[i].octave)];
    const double x = uv.x() + noise(rng) * s, y = uv.y() + noise(rng) * s;
    if (!ctx.camera.in_image(x, y)) continue;
    index_of[i] = f->size();
    f->keys.emplace_back(static_cast<float>(x), static_cast<float>(y), 31.0f, points[i].angle, 0.0f, points[i].octave);
    rows.push_back(points[i].descriptor);
    if (pc.z() < stereo_limit) {
      f->u_right.push_back(static_cast<float>(x - ctx.camera.bf / pc.z() + noise(rng) * s));
      f->depth.push_back(static_cast<float>(pc.z()));
    } else {
      f->u_right.push_back(-1.0f);
      f->depth.push_back(-1.0f);
    }
  }
  if (!rows.empty()) cv::vconcat(rows, f->descriptors);
  f->grid = FeatureGrid(f->keys, ctx.camera.width, ctx.camera.height);
  return f;
}

inline double rotation_error_deg(const Rigid3& a, const Rigid3& b) {
  const Eigen::AngleAxisd d(a.R * b.R.transpose());
  return std::abs(d.angle()) * 180.0 / M_PI;
}

}  // namespace orbgpu::slam::testing
