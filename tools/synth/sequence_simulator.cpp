#include "synth/sequence_simulator.hpp"

#include <cmath>
#include <utility>

#include "synth/image_formation.hpp"
#include "synth/random.hpp"
#include "synth/renderer.hpp"

namespace orbgpu::synth {
namespace {

SynthConfig validated(SynthConfig config) {
  config.validate();
  return config;
}

}  // namespace

SequenceSimulator::SequenceSimulator(SynthConfig config)
    : config_(validated(std::move(config))),
      scene_(make_room_scene(config_.seed, config_.texture_dir)),
      rig_(StereoRig::euroc_like(config_.width, config_.height)),
      trajectory_(make_trajectory(config_.preset, config_.duration_s, config_.seed)),
      camera_timestamps_(sample_timestamps(config_.start_timestamp_ns, config_.duration_s,
                                           config_.camera_rate_hz)),
      imu_timestamps_(sample_timestamps(config_.start_timestamp_ns, config_.duration_s,
                                        config_.imu_rate_hz, /*inclusive_end=*/true)) {
  exposure_phase_ = Random::stream(config_.seed, 0x657870u).uniform(0, 2 * kPi);
}

RigidTransform SequenceSimulator::world_from_camera(double time_s, int camera) const {
  const BodyState state = trajectory_.state(time_s);
  const RigidTransform world_from_body{state.rotation, state.position};
  return world_from_body * rig_.body_from_camera(camera);
}

double SequenceSimulator::exposure_gain(double time_s) const {
  const double slow = std::sin(2 * kPi * time_s / 11.0 + exposure_phase_);
  const double fast = std::sin(2 * kPi * time_s / 3.7 + 2 * exposure_phase_);
  return 1.0 + config_.exposure_variation * (0.7 * slow + 0.3 * fast);
}

// Mean image displacement of the visible surface points during the exposure, measured
// on a 3x3 grid of pixels.
Eigen::Vector2d SequenceSimulator::motion_streak(double time_s, int camera,
                                                 const cv::Mat& depth) const {
  const double half_exposure = config_.exposure_time_s / 2;
  const RigidTransform now = world_from_camera(time_s, camera);
  const RigidTransform camera_before = world_from_camera(time_s - half_exposure, camera).inverse();
  const RigidTransform camera_after = world_from_camera(time_s + half_exposure, camera).inverse();
  const PinholeCamera& pinhole = rig_.camera;
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  int count = 0;
  for (int j = 1; j <= 3; ++j) {
    for (int i = 1; i <= 3; ++i) {
      const int u = pinhole.width * i / 4, v = pinhole.height * j / 4;
      const double z = depth.at<float>(v, u);
      if (z <= 0) continue;
      const Eigen::Vector3d world = now * (z * pinhole.ray(u, v));
      const Eigen::Vector3d before = camera_before * world, after = camera_after * world;
      if (before.z() <= 0 || after.z() <= 0) continue;
      sum += pinhole.project(after) - pinhole.project(before);
      ++count;
    }
  }
  return count > 0 ? Eigen::Vector2d(sum / count) : Eigen::Vector2d::Zero();
}

cv::Mat SequenceSimulator::render_frame(std::size_t index, int camera) const {
  const double time_s = seconds_since(config_.start_timestamp_ns, camera_timestamps_.at(index));
  const RenderedView view = render_view(scene_, rig_.camera, world_from_camera(time_s, camera));
  SensorEffects effects;
  effects.gain = exposure_gain(time_s);
  effects.noise_sigma = config_.noise_sigma;
  if (config_.blur) {
    effects.motion_streak_px = motion_streak(time_s, camera, view.depth);
    effects.defocus_sigma_px = config_.defocus_sigma_px;
  }
  Random noise = Random::stream(config_.seed, 0x6e6f6973u + index, static_cast<std::uint64_t>(camera));
  return form_image(view.radiance, effects, noise);
}

InertialData SequenceSimulator::inertial_data() const {
  ImuSimulationOptions options;
  options.noise = config_.imu_noise;
  options.seed = config_.seed;
  return simulate_imu(trajectory_, config_.start_timestamp_ns, imu_timestamps_, options);
}

}  // namespace orbgpu::synth
