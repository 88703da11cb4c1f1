#include "synth/trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "synth/random.hpp"
#include "synth/rigid_transform.hpp"

namespace orbgpu::synth {

SmoothSignal::SmoothSignal(double offset, double rate, std::vector<Sinusoid> terms)
    : offset_(offset), rate_(rate), terms_(std::move(terms)) {}

double SmoothSignal::value(double t) const {
  double sum = offset_ + rate_ * t;
  for (const Sinusoid& s : terms_) sum += s.amplitude * std::sin(s.angular_frequency * t + s.phase);
  return sum;
}

double SmoothSignal::first_derivative(double t) const {
  double sum = rate_;
  for (const Sinusoid& s : terms_) {
    sum += s.amplitude * s.angular_frequency * std::cos(s.angular_frequency * t + s.phase);
  }
  return sum;
}

double SmoothSignal::second_derivative(double t) const {
  double sum = 0;
  for (const Sinusoid& s : terms_) {
    const double w = s.angular_frequency;
    sum -= s.amplitude * w * w * std::sin(w * t + s.phase);
  }
  return sum;
}

double SmoothSignal::max_excursion() const {
  double sum = 0;
  for (const Sinusoid& s : terms_) sum += std::abs(s.amplitude);
  return sum;
}

Trajectory::Trajectory(std::array<SmoothSignal, 3> position, SmoothSignal yaw, SmoothSignal pitch,
                       SmoothSignal roll)
    : position_(std::move(position)),
      yaw_(std::move(yaw)),
      pitch_(std::move(pitch)),
      roll_(std::move(roll)) {}

BodyState Trajectory::state(double t) const {
  BodyState s;
  for (int axis = 0; axis < 3; ++axis) {
    s.position[axis] = position_[axis].value(t);
    s.velocity[axis] = position_[axis].first_derivative(t);
    s.acceleration[axis] = position_[axis].second_derivative(t);
  }
  const double yaw = yaw_.value(t), pitch = pitch_.value(t), roll = roll_.value(t);
  const double yaw_rate = yaw_.first_derivative(t);
  const double pitch_rate = pitch_.first_derivative(t);
  const double roll_rate = roll_.first_derivative(t);
  s.rotation = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  // Body rates of the ZYX Euler sequence.
  const double sr = std::sin(roll), cr = std::cos(roll);
  const double sp = std::sin(pitch), cp = std::cos(pitch);
  s.angular_velocity = {roll_rate - yaw_rate * sp, pitch_rate * cr + yaw_rate * sr * cp,
                        -pitch_rate * sr + yaw_rate * cr * cp};
  return s;
}

Preset parse_preset(const std::string& name) {
  if (name == "handheld") return Preset::handheld;
  if (name == "drone") return Preset::drone;
  if (name == "loop") return Preset::loop;
  throw std::invalid_argument("unknown preset '" + name + "' (expected one of: " +
                              preset_names() + ")");
}

std::string preset_name(Preset preset) {
  switch (preset) {
    case Preset::handheld: return "handheld";
    case Preset::drone: return "drone";
    case Preset::loop: return "loop";
  }
  return "unknown";
}

std::string preset_names() { return "handheld, drone, loop"; }

namespace {

constexpr double kTwoPi = 2.0 * kPi;
constexpr double kEyeHeight = 1.5;

// Sinusoids with random phases and frequencies in [low_hz, high_hz].
std::vector<Sinusoid> random_terms(Random& random, std::initializer_list<double> amplitudes,
                                   double low_hz, double high_hz) {
  std::vector<Sinusoid> terms;
  for (const double amplitude : amplitudes) {
    terms.push_back({amplitude, kTwoPi * random.uniform(low_hz, high_hz),
                     random.uniform(0, kTwoPi)});
  }
  return terms;
}

Trajectory handheld(Random& random) {
  // Slow walk with a hand-held rig: < 0.5 m/s, gentle panning and a little tremor.
  const SmoothSignal x(random.uniform(-0.5, 0.5), 0, random_terms(random, {0.4, 0.15}, 0.04, 0.2));
  const SmoothSignal y(random.uniform(-0.4, 0.4), 0, random_terms(random, {0.3, 0.1}, 0.04, 0.2));
  const SmoothSignal z(kEyeHeight, 0, random_terms(random, {0.08, 0.03}, 0.1, 0.4));
  std::vector<Sinusoid> yaw_terms = random_terms(random, {0.7, 0.2}, 0.03, 0.12);
  const SmoothSignal yaw(random.uniform(0, kTwoPi), 0, yaw_terms);
  std::vector<Sinusoid> pitch_terms = random_terms(random, {0.12, 0.004}, 0.05, 0.2);
  pitch_terms.back().angular_frequency = kTwoPi * random.uniform(2.0, 3.0);  // tremor
  const SmoothSignal pitch(0, 0, pitch_terms);
  std::vector<Sinusoid> roll_terms = random_terms(random, {0.05, 0.003}, 0.05, 0.2);
  roll_terms.back().angular_frequency = kTwoPi * random.uniform(2.0, 3.0);
  const SmoothSignal roll(0, 0, roll_terms);
  return Trajectory({x, y, z}, yaw, pitch, roll);
}

Trajectory drone(Random& random) {
  // Agile flight: up to ~2 m/s, tilting into accelerations, continuous yawing.
  const SmoothSignal x(random.uniform(-0.3, 0.3), 0, random_terms(random, {1.2, 0.4}, 0.15, 0.35));
  const SmoothSignal y(random.uniform(-0.2, 0.2), 0, random_terms(random, {0.9, 0.3}, 0.15, 0.35));
  const SmoothSignal z(kEyeHeight + 0.1, 0, random_terms(random, {0.25, 0.1}, 0.1, 0.4));
  const double yaw_drift = random.uniform(0.15, 0.35) * (random.uniform() < 0.5 ? -1 : 1);
  const SmoothSignal yaw(random.uniform(0, kTwoPi), yaw_drift,
                         random_terms(random, {0.8, 0.2}, 0.08, 0.25));
  const SmoothSignal pitch(0, 0, random_terms(random, {0.12, 0.05}, 0.3, 0.8));
  const SmoothSignal roll(0, 0, random_terms(random, {0.12, 0.05}, 0.3, 0.8));
  return Trajectory({x, y, z}, yaw, pitch, roll);
}

Trajectory loop(Random& random, double duration_s) {
  // n laps of an ellipse; every term is a harmonic of the lap rate, so the
  // trajectory is periodic over the duration and returns to its start.
  const int laps = std::max(1, static_cast<int>(std::lround(duration_s / 20.0)));
  const double lap_rate = kTwoPi * laps / duration_s;
  const double size = std::min(1.0, (duration_s / laps) / 12.0);
  const double phase = random.uniform(0, kTwoPi);
  const double wobble = random.uniform(0, kTwoPi);
  const SmoothSignal x(0, 0, {{1.5 * size, lap_rate, phase + kPi / 2},
                              {0.2 * size, 2 * lap_rate, wobble}});
  const SmoothSignal y(0, 0, {{1.1 * size, lap_rate, phase}, {0.15 * size, 3 * lap_rate, wobble}});
  const SmoothSignal z(kEyeHeight, 0, {{0.12, 2 * lap_rate, random.uniform(0, kTwoPi)}});
  // Heading follows the direction of travel (counter-clockwise), looking a bit outward.
  const SmoothSignal yaw(phase + kPi / 2 - 0.4, lap_rate, {{0.25, lap_rate, wobble}});
  const SmoothSignal pitch(0, 0, {{0.08, 2 * lap_rate, random.uniform(0, kTwoPi)}});
  const SmoothSignal roll(0, 0, {{0.05, 3 * lap_rate, random.uniform(0, kTwoPi)}});
  return Trajectory({x, y, z}, yaw, pitch, roll);
}

}  // namespace

Trajectory make_trajectory(Preset preset, double duration_s, std::uint64_t seed) {
  if (!(duration_s > 0)) throw std::invalid_argument("trajectory duration must be positive");
  Random random = Random::stream(seed, 0x7472616au, static_cast<std::uint64_t>(preset));
  switch (preset) {
    case Preset::handheld: return handheld(random);
    case Preset::drone: return drone(random);
    case Preset::loop: return loop(random, duration_s);
  }
  throw std::invalid_argument("unknown preset");
}

}  // namespace orbgpu::synth
