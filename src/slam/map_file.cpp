#include "orbgpu/slam/map_file.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>
#include <vector>

#include "byte_codec.hpp"
#include "orbgpu/slam/imu_preintegration.hpp"
#include "orbgpu/slam/keyframe.hpp"
#include "orbgpu/slam/map_point.hpp"

namespace orbgpu::slam {

namespace {

using detail::ByteReader;
using detail::ByteWriter;
using detail::DecodeError;

constexpr unsigned char kMagic[8] = {'O', 'R', 'B', 'G', 'P', 'U', 'M', 'P'};
constexpr std::size_t kHeaderBytes = 8 + 4 + 4 + 8 + 8;
constexpr std::uint64_t kNone = std::numeric_limits<std::uint64_t>::max();
constexpr int kDescriptorBytes = 32;
// Section tags, in the order they appear.
constexpr std::uint32_t kRigTag = 0x20474952;        // "RIG "
constexpr std::uint32_t kKeyframesTag = 0x4d52464b;  // "KFRM"
constexpr std::uint32_t kPointsTag = 0x5354504d;     // "MPTS"
constexpr std::uint32_t kInertialTag = 0x20554d49;   // "IMU " (version 2, stereo-inertial maps)
constexpr std::uint32_t kChainTag = 0x4e484349;      // "ICHN" (version 3, with the inertial one)
constexpr std::uint32_t kSections = 3;               // and the inertial ones where a run has them
// Smallest encodings, which bound the counts a reader accepts.
constexpr std::size_t kKeypointBytes = 7 * 4 + kDescriptorBytes + 4 + 4 + 8;
constexpr std::size_t kKeyframeMinBytes = 8 + 8 + 8 + 12 * 8 + 1 + 8 + 4 + 1 + 21 * 8 + 4;
constexpr std::size_t kPointMinBytes = 8 + 6 * 8 + kDescriptorBytes + 2 * 8 + 8 + 8 + 4 + 4 + 4;
constexpr std::size_t kObservationBytes = 8 + 4;
constexpr std::size_t kChainLinkMinBytes = 8 + 1;
constexpr std::size_t kImuStepBytes = 7 * 8;

std::string describe(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

// --- encoding ---------------------------------------------------------------------------------

void put_matrix(ByteWriter& w, const Eigen::Matrix3d& m) {
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) w.f64(m(r, c));
}
void put_vector(ByteWriter& w, const Eigen::Vector3d& v) {
  for (int i = 0; i < 3; ++i) w.f64(v(i));
}

void put_rig(ByteWriter& w, const FrameContext& ctx) {
  const StereoCamera& c = ctx.camera;
  for (const double v : {c.fx, c.fy, c.cx, c.cy, c.bf}) w.f64(v);
  w.i32(c.width);
  w.i32(c.height);
  w.u32(static_cast<std::uint32_t>(ctx.scales.scale_factors.size()));
  for (const float s : ctx.scales.scale_factors) w.f32(s);
}

// Compact ids: the position of an original id in the sorted list of saved ids.
std::uint64_t compact(const std::vector<std::uint64_t>& ids, std::uint64_t id) {
  const auto it = std::lower_bound(ids.begin(), ids.end(), id);
  return it != ids.end() && *it == id ? static_cast<std::uint64_t>(it - ids.begin()) : kNone;
}

void put_keyframe(ByteWriter& w, const KeyFrame& kf, const std::vector<std::uint64_t>& kf_ids,
                  const std::vector<std::uint64_t>& point_ids) {
  w.u64(compact(kf_ids, kf.id));
  w.u64(kf.frame_id);
  w.i64(kf.timestamp_ns);
  put_matrix(w, kf.T_cw.R);
  put_vector(w, kf.T_cw.t);
  w.u8(kf.is_root ? 1 : 0);
  w.u64(kf.parent ? compact(kf_ids, kf.parent->id) : kNone);
  // Loop edges to saved keyframes (kf_ids holds only the good ones; ordered by id, as the set is).
  std::vector<std::uint64_t> loops;
  for (const KeyFrame* other : kf.loop_edges)
    if (const std::uint64_t id = compact(kf_ids, other->id); id != kNone) loops.push_back(id);
  w.u32(static_cast<std::uint32_t>(loops.size()));
  for (const std::uint64_t id : loops) w.u64(id);
  w.u8(kf.has_nav ? 1 : 0);
  put_matrix(w, kf.nav.R_wb);
  put_vector(w, kf.nav.p_wb);
  put_vector(w, kf.nav.v_wb);
  put_vector(w, kf.nav.bias.gyro);
  put_vector(w, kf.nav.bias.accel);
  const FrameFeatures& f = *kf.features;
  w.u32(static_cast<std::uint32_t>(f.size()));
  for (int i = 0; i < f.size(); ++i) {
    const cv::KeyPoint& k = f.keys[static_cast<std::size_t>(i)];
    w.f32(k.pt.x);
    w.f32(k.pt.y);
    w.f32(k.size);
    w.f32(k.angle);
    w.f32(k.response);
    w.i32(k.octave);
    w.i32(k.class_id);
    w.raw(f.descriptor(i), kDescriptorBytes);
    w.f32(f.u_right[static_cast<std::size_t>(i)]);
    w.f32(f.depth[static_cast<std::size_t>(i)]);
    // Only links both sides agree on (a keyframe local mapping has not processed yet refers to
    // points that do not observe it).
    const MapPoint* p = kf.points[static_cast<std::size_t>(i)];
    const bool linked = p && !p->bad && p->index_in(const_cast<KeyFrame*>(&kf)) == i;
    w.u64(linked ? compact(point_ids, p->id) : kNone);
  }
}

void put_point(ByteWriter& w, const MapPoint& p, const std::vector<std::uint64_t>& kf_ids,
               const std::vector<std::uint64_t>& point_ids) {
  w.u64(compact(point_ids, p.id));
  put_vector(w, p.position);
  put_vector(w, p.normal);
  w.raw(p.descriptor.ptr<unsigned char>(0), kDescriptorBytes);
  w.f64(p.min_distance);
  w.f64(p.max_distance);
  std::vector<std::pair<std::uint64_t, int>> obs;
  for (const auto& [kf, index] : p.observations()) {
    const std::uint64_t id = compact(kf_ids, kf->id);
    if (id != kNone && kf->points.at(static_cast<std::size_t>(index)) == &p) obs.emplace_back(id, index);
  }
  std::uint64_t reference = p.reference ? compact(kf_ids, p.reference->id) : kNone;
  if (reference == kNone && !obs.empty()) reference = obs.front().first;
  w.u64(reference);
  // first_kf_id: the first saved keyframe not older than the point's first one.
  const auto first = std::lower_bound(kf_ids.begin(), kf_ids.end(), p.first_kf_id);
  w.u64(static_cast<std::uint64_t>(first - kf_ids.begin()));
  w.i32(p.visible);
  w.i32(p.found);
  w.u32(static_cast<std::uint32_t>(obs.size()));
  for (const auto& [id, index] : obs) {
    w.u64(id);
    w.u32(static_cast<std::uint32_t>(index));
  }
}

void put_inertial(ByteWriter& w, const InertialMapState& s) {
  w.u8(s.imu_initialized ? 1 : 0);
  w.u32(static_cast<std::uint32_t>(s.refinements));
  w.i64(s.initialized_at_ns);
  put_vector(w, s.bias.gyro);
  put_vector(w, s.bias.accel);
}

void put_preintegration(ByteWriter& w, const ImuPreintegration& p) {
  const ImuPreintegration::Stored s = p.stored();
  put_vector(w, s.bias.gyro);
  put_vector(w, s.bias.accel);
  for (const double v : {s.noise.rate_hz, s.noise.gyro_noise_density, s.noise.gyro_random_walk,
                         s.noise.accel_noise_density, s.noise.accel_random_walk})
    w.f64(v);
  w.u8(s.scheme == ImuIntegration::MidRotation ? 1 : 0);
  w.i32(s.samples_inside);
  w.f64(s.largest_gap_s);
  w.f64(s.dt);
  put_matrix(w, s.dR);
  put_vector(w, s.dV);
  put_vector(w, s.dP);
  for (const Eigen::Matrix3d* m : {&s.JRg, &s.JVg, &s.JVa, &s.JPg, &s.JPa}) put_matrix(w, *m);
  for (int r = 0; r < 15; ++r)
    for (int c = 0; c < 15; ++c) w.f64(s.C(r, c));
  w.u32(static_cast<std::uint32_t>(s.steps.size()));
  for (const ImuPreintegration::Step& step : s.steps) {
    put_vector(w, step.accel);
    put_vector(w, step.gyro);
    w.f64(step.dt);
  }
}

// The inertial chain of the saved keyframes, in their order: each one's previous keyframe in time
// (where that one is saved too) and the IMU preintegrated from it (where the run had one).
void put_chain(ByteWriter& w, const std::vector<const KeyFrame*>& kfs, const std::vector<std::uint64_t>& kf_ids) {
  w.u32(static_cast<std::uint32_t>(kfs.size()));
  for (const KeyFrame* kf : kfs) {
    const std::uint64_t previous = kf->previous ? compact(kf_ids, kf->previous->id) : kNone;
    w.u64(previous);
    const bool measured = previous != kNone && kf->imu_from_previous;
    w.u8(measured ? 1 : 0);
    if (measured) put_preintegration(w, *kf->imu_from_previous);
  }
}

void put_section(ByteWriter& payload, std::uint32_t tag, const ByteWriter& contents) {
  payload.u32(tag);
  payload.u64(contents.bytes().size());
  payload.append(contents.bytes());
}

// --- decoding ---------------------------------------------------------------------------------

Eigen::Matrix3d get_matrix(ByteReader& r) {
  Eigen::Matrix3d m;
  for (int row = 0; row < 3; ++row)
    for (int c = 0; c < 3; ++c) m(row, c) = r.f64();
  return m;
}
Eigen::Vector3d get_vector(ByteReader& r) {
  Eigen::Vector3d v;
  for (int i = 0; i < 3; ++i) v(i) = r.f64();
  return v;
}

struct StoredKeyframe {
  std::uint64_t frame_id = 0;
  std::int64_t timestamp_ns = 0;
  Rigid3 T_cw;
  bool is_root = false;
  std::uint64_t parent = kNone;
  std::vector<std::uint64_t> loop_edges;
  bool has_nav = false;
  NavState nav;
  std::shared_ptr<FrameFeatures> features;
  std::vector<std::uint64_t> points;
};

struct StoredPoint {
  Eigen::Vector3d position, normal;
  cv::Mat descriptor;
  double min_distance = 0, max_distance = 0;
  std::uint64_t reference = 0, first_kf_id = 0;
  int visible = 0, found = 0;
  std::vector<std::pair<std::uint64_t, int>> observations;
};

bool close(double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(1.0, std::max(std::abs(a), std::abs(b))); }

// The map's rig against the run's: the message names the first difference.
void check_rig(ByteReader& r, const FrameContext& ctx) {
  const StereoCamera& c = ctx.camera;
  const char* names[] = {"fx", "fy", "cx", "cy", "bf"};
  const double run[] = {c.fx, c.fy, c.cx, c.cy, c.bf};
  for (int i = 0; i < 5; ++i) {
    const double stored = r.f64();
    if (!close(stored, run[i]))
      r.fail(std::string("was made with another calibration: camera ") + names[i] + " " + describe(stored) +
             " in the map, " + describe(run[i]) + " in this run");
  }
  const int width = r.i32(), height = r.i32();
  if (width != c.width || height != c.height)
    r.fail("was made with another calibration: images " + std::to_string(width) + "x" + std::to_string(height) +
           " in the map, " + std::to_string(c.width) + "x" + std::to_string(c.height) + " in this run");
  const std::size_t levels = r.count(4, "scale level");
  if (levels != ctx.scales.scale_factors.size())
    r.fail("was made with another feature pyramid: " + std::to_string(levels) + " levels in the map, " +
           std::to_string(ctx.scales.scale_factors.size()) + " in this run");
  for (std::size_t l = 0; l < levels; ++l) {
    const float s = r.f32();
    if (!close(s, ctx.scales.scale_factors[l]))
      r.fail("was made with another feature pyramid: scale " + describe(s) + " at level " + std::to_string(l) +
             " in the map, " + describe(ctx.scales.scale_factors[l]) + " in this run");
  }
}

StoredKeyframe get_keyframe(ByteReader& r, std::uint64_t expected_id, const FrameContext& ctx) {
  StoredKeyframe k;
  const std::uint64_t id = r.u64();
  if (id != expected_id) r.fail("keyframe " + std::to_string(expected_id) + " has id " + std::to_string(id));
  k.frame_id = r.u64();
  k.timestamp_ns = r.i64();
  k.T_cw.R = get_matrix(r);
  k.T_cw.t = get_vector(r);
  k.is_root = r.flag();
  k.parent = r.u64();
  k.loop_edges.resize(r.count(8, "loop edge"));
  for (std::uint64_t& id : k.loop_edges) id = r.u64();
  k.has_nav = r.flag();
  k.nav.R_wb = get_matrix(r);
  k.nav.p_wb = get_vector(r);
  k.nav.v_wb = get_vector(r);
  k.nav.bias.gyro = get_vector(r);
  k.nav.bias.accel = get_vector(r);
  const std::size_t n = r.count(kKeypointBytes, "keypoint");
  auto f = std::make_shared<FrameFeatures>();
  f->keys.resize(n);
  f->descriptors = cv::Mat(static_cast<int>(n), kDescriptorBytes, CV_8U);
  f->u_right.resize(n);
  f->depth.resize(n);
  k.points.resize(n);
  const int levels = ctx.scales.levels();
  for (std::size_t i = 0; i < n; ++i) {
    cv::KeyPoint& key = f->keys[i];
    key.pt.x = r.f32();
    key.pt.y = r.f32();
    key.size = r.f32();
    key.angle = r.f32();
    key.response = r.f32();
    key.octave = r.i32();
    key.class_id = r.i32();
    if (key.octave < 0 || key.octave >= levels)
      r.fail("keypoint " + std::to_string(i) + " of keyframe " + std::to_string(id) + " has octave " +
             std::to_string(key.octave) + " (the pyramid has " + std::to_string(levels) + " levels)");
    if (!std::isfinite(key.pt.x) || !std::isfinite(key.pt.y))
      r.fail("keypoint " + std::to_string(i) + " of keyframe " + std::to_string(id) + " is not finite");
    std::copy_n(r.raw(kDescriptorBytes, "a descriptor"), kDescriptorBytes, f->descriptors.ptr<unsigned char>(static_cast<int>(i)));
    f->u_right[i] = r.f32();
    f->depth[i] = r.f32();
    k.points[i] = r.u64();
  }
  f->grid = FeatureGrid(f->keys, ctx.camera.width, ctx.camera.height);
  k.features = std::move(f);
  return k;
}

StoredPoint get_point(ByteReader& r, std::uint64_t expected_id, std::size_t keyframes) {
  StoredPoint p;
  const std::uint64_t id = r.u64();
  if (id != expected_id) r.fail("map point " + std::to_string(expected_id) + " has id " + std::to_string(id));
  p.position = get_vector(r);
  p.normal = get_vector(r);
  p.descriptor = cv::Mat(1, kDescriptorBytes, CV_8U);
  std::copy_n(r.raw(kDescriptorBytes, "a descriptor"), kDescriptorBytes, p.descriptor.ptr<unsigned char>(0));
  p.min_distance = r.f64();
  p.max_distance = r.f64();
  p.reference = r.u64();
  p.first_kf_id = r.u64();
  p.visible = r.i32();
  p.found = r.i32();
  if (p.reference >= keyframes)
    r.fail("map point " + std::to_string(id) + " refers to keyframe " + std::to_string(p.reference) + " of " +
           std::to_string(keyframes));
  if (!p.position.allFinite()) r.fail("map point " + std::to_string(id) + " has no finite position");
  const std::size_t n = r.count(kObservationBytes, "observation");
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint64_t kf = r.u64();
    const std::uint32_t index = r.u32();
    if (kf >= keyframes)
      r.fail("map point " + std::to_string(id) + " is observed in keyframe " + std::to_string(kf) + " of " +
             std::to_string(keyframes));
    if (!p.observations.empty() && kf <= p.observations.back().first)
      r.fail("map point " + std::to_string(id) + ": observations out of order");
    p.observations.emplace_back(kf, static_cast<int>(index));
  }
  return p;
}

InertialMapState get_inertial(ByteReader& r) {
  InertialMapState s;
  s.imu_initialized = r.flag();
  const std::uint32_t refinements = r.u32();
  if (refinements > 2) r.fail("the inertial state has " + std::to_string(refinements) + " refinements (at most 2)");
  s.refinements = static_cast<int>(refinements);
  s.initialized_at_ns = r.i64();
  s.bias.gyro = get_vector(r);
  s.bias.accel = get_vector(r);
  if (!s.bias.gyro.allFinite() || !s.bias.accel.allFinite()) r.fail("the inertial state's bias is not finite");
  return s;
}

struct StoredLink {
  std::uint64_t previous = kNone;
  std::shared_ptr<ImuPreintegration> preintegration;
};

// `what` names the interval in the messages; a read that fails names the field it was in.
std::shared_ptr<ImuPreintegration> get_preintegration(ByteReader& r, const std::string& what) {
  ImuPreintegration::Stored s;
  const char* field = "linearization bias";
  try {
    s.bias.gyro = get_vector(r);
    s.bias.accel = get_vector(r);
    field = "noise model";
    s.noise.rate_hz = r.f64();
    s.noise.gyro_noise_density = r.f64();
    s.noise.gyro_random_walk = r.f64();
    s.noise.accel_noise_density = r.f64();
    s.noise.accel_random_walk = r.f64();
    field = "integration scheme";
    const std::uint8_t scheme = r.u8();
    if (scheme > 1) r.fail(what + " has integration scheme " + std::to_string(scheme) + " (0 or 1)");
    s.scheme = scheme == 1 ? ImuIntegration::MidRotation : ImuIntegration::OrbSlam3;
    field = "sample report";
    s.samples_inside = r.i32();
    s.largest_gap_s = r.f64();
    field = "deltas";
    s.dt = r.f64();
    s.dR = get_matrix(r);
    s.dV = get_vector(r);
    s.dP = get_vector(r);
    field = "bias Jacobians";
    for (Eigen::Matrix3d* m : {&s.JRg, &s.JVg, &s.JVa, &s.JPg, &s.JPa}) *m = get_matrix(r);
    field = "covariance";
    for (int row = 0; row < 15; ++row)
      for (int c = 0; c < 15; ++c) s.C(row, c) = r.f64();
    field = "steps";
    s.steps.resize(r.count(kImuStepBytes, "IMU step"));
    for (ImuPreintegration::Step& step : s.steps) {
      step.accel = get_vector(r);
      step.gyro = get_vector(r);
      step.dt = r.f64();
    }
  } catch (DecodeError& e) {
    if (e.reason.rfind(what, 0) != 0) e.reason = what + ", its " + field + ": " + e.reason;
    throw;
  }
  try {
    return std::make_shared<ImuPreintegration>(ImuPreintegration::restore(s));
  } catch (const std::invalid_argument& e) {
    r.fail(what + " is invalid (" + e.what() + ")");
  }
}

// The chain section: for each of the `keyframes` keyframes, in order, its previous keyframe
// (kNone: none) and whether the IMU between them follows, then that preintegration.
std::vector<StoredLink> get_chain(ByteReader& r, std::size_t keyframes) {
  const std::size_t n = r.count(kChainLinkMinBytes, "IMU chain link");
  if (n != keyframes)
    r.fail("the IMU chain has " + std::to_string(n) + " keyframes, the map " + std::to_string(keyframes));
  std::vector<StoredLink> links(n);
  std::vector<bool> has_next(n, false);
  for (std::size_t k = 0; k < n; ++k) {
    const std::string name = "keyframe " + std::to_string(k) + " of the IMU chain";
    StoredLink& link = links[k];
    try {
      link.previous = r.u64();
      if (link.previous != kNone && link.previous >= k)
        r.fail(name + " follows keyframe " + std::to_string(link.previous) + ", which is not an earlier one");
      if (link.previous != kNone && has_next[link.previous])
        r.fail(name + " follows keyframe " + std::to_string(link.previous) + ", which another keyframe follows");
      if (link.previous != kNone) has_next[link.previous] = true;
      const bool measured = r.flag();
      if (measured && link.previous == kNone) r.fail(name + " has an IMU preintegration but no previous keyframe");
      if (measured)
        link.preintegration = get_preintegration(r, "the IMU preintegration of keyframe " + std::to_string(k) +
                                                        " (from keyframe " + std::to_string(link.previous) + ")");
    } catch (DecodeError& e) {
      if (e.reason.rfind(name, 0) != 0 && e.reason.rfind("the IMU preintegration", 0) != 0) e.reason = name + ": " + e.reason;
      throw;
    }
  }
  return links;
}

// The contents of the next section, which must be `tag`.
ByteReader section(ByteReader& r, std::uint32_t tag, const char* name) {
  const std::uint32_t found = r.u32();
  if (found != tag) r.fail(std::string("expected the ") + name + " section");
  const std::uint64_t length = r.u64();
  if (length > r.remaining()) r.fail(std::string("the ") + name + " section is longer than the file");
  const std::size_t begin = r.offset();
  return ByteReader(r.raw(static_cast<std::size_t>(length), name), static_cast<std::size_t>(length), begin);
}

void expect_end(const ByteReader& r, const char* name) {
  if (r.remaining() != 0) r.fail(std::to_string(r.remaining()) + " unread bytes at the end of the " + name + " section");
}

std::vector<unsigned char> read_file(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) throw MapFileError(file, "does not exist");
  if (std::filesystem::is_directory(file, ec)) throw MapFileError(file, "is a directory, not a map file");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw MapFileError(file, "cannot be opened");
  std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw MapFileError(file, "cannot be read");
  return bytes;
}

// Fills `map` (empty) from the decoded payload of `sections` sections.
MapFileSummary build(ByteReader& payload, std::uint32_t sections, const std::shared_ptr<const FrameContext>& ctx,
                     Map& map) {
  ByteReader rig = section(payload, kRigTag, "camera");
  check_rig(rig, *ctx);
  expect_end(rig, "camera");

  ByteReader kfs = section(payload, kKeyframesTag, "keyframe");
  const std::size_t n_kf = kfs.count(kKeyframeMinBytes, "keyframe");
  if (n_kf == 0) kfs.fail("the map has no keyframe");
  std::vector<StoredKeyframe> stored_kfs;
  stored_kfs.reserve(n_kf);
  for (std::size_t i = 0; i < n_kf; ++i) {
    stored_kfs.push_back(get_keyframe(kfs, i, *ctx));
    const std::uint64_t parent = stored_kfs.back().parent;
    if (parent != kNone && parent >= n_kf)
      kfs.fail("keyframe " + std::to_string(i) + " has parent " + std::to_string(parent) + " of " + std::to_string(n_kf));
    for (const std::uint64_t other : stored_kfs.back().loop_edges)
      if (other >= n_kf || other == i)
        kfs.fail("keyframe " + std::to_string(i) + " has a loop edge to keyframe " + std::to_string(other) + " of " +
                 std::to_string(n_kf));
  }
  expect_end(kfs, "keyframe");

  ByteReader pts = section(payload, kPointsTag, "map point");
  const std::size_t n_pt = pts.count(kPointMinBytes, "map point");
  std::vector<StoredPoint> stored_points;
  stored_points.reserve(n_pt);
  for (std::size_t i = 0; i < n_pt; ++i) stored_points.push_back(get_point(pts, i, n_kf));
  expect_end(pts, "map point");
  std::optional<InertialMapState> inertial;
  if (sections > kSections) {
    ByteReader imu = section(payload, kInertialTag, "inertial");
    inertial = get_inertial(imu);
    expect_end(imu, "inertial");
  }
  std::vector<StoredLink> chain;
  if (sections > kSections + 1) {
    ByteReader links = section(payload, kChainTag, "IMU chain");
    chain = get_chain(links, n_kf);
    expect_end(links, "IMU chain");
  }
  if (payload.remaining() != 0) payload.fail("unknown data after the last section");

  // Every link both ways: a keyframe's point observes it at that keypoint, and back.
  for (std::size_t k = 0; k < n_kf; ++k)
    for (std::size_t i = 0; i < stored_kfs[k].points.size(); ++i) {
      const std::uint64_t p = stored_kfs[k].points[i];
      if (p == kNone) continue;
      const auto& obs = p < n_pt ? stored_points[p].observations : std::vector<std::pair<std::uint64_t, int>>{};
      const bool linked = std::find(obs.begin(), obs.end(), std::make_pair(static_cast<std::uint64_t>(k), static_cast<int>(i))) != obs.end();
      if (!linked)
        payload.fail("keypoint " + std::to_string(i) + " of keyframe " + std::to_string(k) + " refers to map point " +
                     std::to_string(p) + ", which does not observe it");
    }
  for (std::size_t p = 0; p < n_pt; ++p)
    for (const auto& [k, index] : stored_points[p].observations) {
      const auto& kf_points = stored_kfs[k].points;
      if (index < 0 || static_cast<std::size_t>(index) >= kf_points.size() || kf_points[static_cast<std::size_t>(index)] != p)
        payload.fail("map point " + std::to_string(p) + " observes keypoint " + std::to_string(index) + " of keyframe " +
                     std::to_string(k) + ", which does not refer to it");
    }

  std::vector<KeyFrame*> keyframes;
  keyframes.reserve(n_kf);
  for (StoredKeyframe& s : stored_kfs) {
    Frame frame(s.frame_id, s.timestamp_ns, ctx, s.features);
    frame.T_cw = s.T_cw;
    KeyFrame* kf = map.create_keyframe(frame);
    kf->is_root = s.is_root;
    kf->has_nav = s.has_nav;
    kf->nav = s.nav;
    keyframes.push_back(kf);
  }
  std::vector<MapPoint*> points;
  points.reserve(n_pt);
  for (StoredPoint& s : stored_points) {
    MapPoint* p = map.create_point(s.position, keyframes[s.reference], s.descriptor);
    p->normal = s.normal;
    p->min_distance = s.min_distance;
    p->max_distance = s.max_distance;
    p->first_kf_id = s.first_kf_id;
    p->visible = s.visible;
    p->found = s.found;
    for (const auto& [k, index] : s.observations) {
      p->add_observation(keyframes[k], index);
      keyframes[k]->add_point(p, index);
    }
    points.push_back(p);
  }
  for (KeyFrame* kf : keyframes) map.add(kf);
  for (MapPoint* p : points) map.add(p);
  for (KeyFrame* kf : keyframes) kf->update_connections();
  // The stored spanning tree replaces the one update_connections() guessed.
  for (KeyFrame* kf : keyframes) {
    kf->parent = nullptr;
    kf->children.clear();
  }
  for (std::size_t k = 0; k < n_kf; ++k)
    if (stored_kfs[k].parent != kNone) {
      keyframes[k]->parent = keyframes[stored_kfs[k].parent];
      keyframes[stored_kfs[k].parent]->children.insert(keyframes[k]);
    }
  for (std::size_t k = 0; k < chain.size(); ++k)
    if (chain[k].previous != kNone) {
      keyframes[k]->previous = keyframes[chain[k].previous];
      keyframes[chain[k].previous]->next = keyframes[k];
      keyframes[k]->imu_from_previous = std::move(chain[k].preintegration);
    }
  for (std::size_t k = 0; k < n_kf; ++k)
    for (const std::uint64_t other : stored_kfs[k].loop_edges) {
      keyframes[k]->loop_edges.insert(keyframes[other]);
      keyframes[other]->loop_edges.insert(keyframes[k]);
    }
  return {n_kf, n_pt, 0, inertial};
}

}  // namespace

MapFileError::MapFileError(const std::filesystem::path& file, const std::string& reason)
    : std::runtime_error("map file " + file.string() + ": " + reason), file_(file) {}

MapFileSummary save_map(const Map& map, const FrameContext& context, const std::filesystem::path& file,
                        const std::optional<InertialMapState>& inertial) {
  if (inertial && (!inertial->bias.gyro.allFinite() || !inertial->bias.accel.allFinite()))
    throw std::invalid_argument("save_map: the inertial state's bias is not finite");
  if (inertial && (inertial->refinements < 0 || inertial->refinements > 2))
    throw std::invalid_argument("save_map: the inertial state has " + std::to_string(inertial->refinements) +
                                " refinements (0-2)");
  std::vector<const KeyFrame*> kfs;
  std::vector<std::uint64_t> kf_ids, point_ids;
  for (const KeyFrame* kf : map.keyframes())
    if (!kf->bad) {
      kfs.push_back(kf);
      kf_ids.push_back(kf->id);
    }
  if (kfs.empty()) throw MapFileError(file, "not written: the map has no keyframe");
  // A point is kept with at least one observation in a kept keyframe.
  const auto observed = [&kf_ids](const MapPoint* p) {
    for (const auto& [kf, index] : p->observations())
      if (compact(kf_ids, kf->id) != kNone && kf->points.at(static_cast<std::size_t>(index)) == p) return true;
    return false;
  };
  std::vector<const MapPoint*> points;
  for (const MapPoint* p : map.points())
    if (!p->bad && observed(p)) {
      points.push_back(p);
      point_ids.push_back(p->id);
    }
  ByteWriter rig, keyframes, map_points;
  put_rig(rig, context);
  keyframes.u32(static_cast<std::uint32_t>(kfs.size()));
  for (const KeyFrame* kf : kfs) {
    if (kf->features->descriptors.cols != kDescriptorBytes && kf->size() > 0)
      throw MapFileError(file, "not written: keyframe descriptors are not 32 bytes");
    put_keyframe(keyframes, *kf, kf_ids, point_ids);
  }
  map_points.u32(static_cast<std::uint32_t>(points.size()));
  for (const MapPoint* p : points) put_point(map_points, *p, kf_ids, point_ids);
  ByteWriter payload;
  put_section(payload, kRigTag, rig);
  put_section(payload, kKeyframesTag, keyframes);
  put_section(payload, kPointsTag, map_points);
  if (inertial) {
    ByteWriter imu, chain;
    put_inertial(imu, *inertial);
    put_section(payload, kInertialTag, imu);
    put_chain(chain, kfs, kf_ids);
    put_section(payload, kChainTag, chain);
  }

  ByteWriter header;
  header.raw(kMagic, sizeof kMagic);
  header.u32(kMapFormatVersion);
  header.u32(inertial ? kSections + 2 : kSections);
  header.u64(payload.bytes().size());
  header.u64(detail::fnv1a64(payload.bytes().data(), payload.bytes().size()));

  std::filesystem::path partial = file;
  partial += ".partial";
  {
    std::ofstream out(partial, std::ios::binary | std::ios::trunc);
    if (!out) throw MapFileError(file, "cannot be written: " + partial.string() + " cannot be created");
    out.write(reinterpret_cast<const char*>(header.bytes().data()), static_cast<std::streamsize>(header.bytes().size()));
    out.write(reinterpret_cast<const char*>(payload.bytes().data()), static_cast<std::streamsize>(payload.bytes().size()));
    out.flush();
    if (!out) {
      out.close();
      std::error_code ignored;
      std::filesystem::remove(partial, ignored);
      throw MapFileError(file, "cannot be written (" + partial.string() + " failed; is the disk full?)");
    }
  }
  std::error_code ec;
  std::filesystem::rename(partial, file, ec);
  if (ec) {
    std::error_code ignored;
    std::filesystem::remove(partial, ignored);
    throw MapFileError(file, "cannot be replaced: " + ec.message());
  }
  return {kfs.size(), points.size(), static_cast<std::uintmax_t>(header.bytes().size() + payload.bytes().size()),
          inertial};
}

MapFileSummary load_map(const std::filesystem::path& file, std::shared_ptr<const FrameContext> context, Map& map) {
  if (!context) throw std::invalid_argument("load_map: the frame context is null");
  if (!map.all_keyframes().empty() || map.point_count() > 0)
    throw std::invalid_argument("load_map: the map must be empty");
  const std::vector<unsigned char> bytes = read_file(file);
  if (bytes.empty()) throw MapFileError(file, "is empty");
  if (bytes.size() < sizeof kMagic || !std::equal(kMagic, kMagic + sizeof kMagic, bytes.begin()))
    throw MapFileError(file, "is not an orbgpu map file (it does not start with ORBGPUMP)");
  if (bytes.size() < kHeaderBytes)
    throw MapFileError(file, "is truncated: " + std::to_string(bytes.size()) + " bytes, the header alone has " +
                                 std::to_string(kHeaderBytes));
  ByteReader header(bytes.data() + sizeof kMagic, kHeaderBytes - sizeof kMagic, sizeof kMagic);
  const std::uint32_t version = header.u32();
  if (version > kMapFormatVersion)
    throw MapFileError(file, "has format version " + std::to_string(version) + ", newer than this build reads (" +
                                 std::to_string(kMapFormatVersion) + "): update orbgpu");
  if (version == 0) throw MapFileError(file, "has format version 0, which does not exist");
  const std::uint32_t sections = header.u32();
  // Version 1: three sections; 2: and the inertial state; 3: and the inertial state with the IMU chain.
  const std::uint32_t inertial_sections = version == 1 ? kSections : version == 2 ? kSections + 1 : kSections + 2;
  if (sections != kSections && sections != inertial_sections)
    throw MapFileError(file, "announces " + std::to_string(sections) + " sections, version " + std::to_string(version) +
                                 " has " + (inertial_sections > kSections ? std::to_string(kSections) + " or " : std::string()) +
                                 std::to_string(inertial_sections));
  const std::uint64_t length = header.u64();
  const std::uint64_t checksum = header.u64();
  const std::size_t available = bytes.size() - kHeaderBytes;
  if (length > available)
    throw MapFileError(file, "is truncated: the header announces " + std::to_string(length) + " payload bytes, " +
                                 std::to_string(available) + " follow");
  if (length < available)
    throw MapFileError(file, "has " + std::to_string(available - length) + " bytes after its payload");
  if (detail::fnv1a64(bytes.data() + kHeaderBytes, available) != checksum)
    throw MapFileError(file, "is corrupt: the payload's checksum does not match the header's");
  ByteReader payload(bytes.data() + kHeaderBytes, available, kHeaderBytes);
  try {
    MapFileSummary s = build(payload, sections, context, map);
    s.bytes = bytes.size();
    return s;
  } catch (const DecodeError& e) {
    throw MapFileError(file, e.reason + " (at byte " + std::to_string(e.offset) + ")");
  }
}

}  // namespace orbgpu::slam
