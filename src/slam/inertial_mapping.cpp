#include "inertial_mapping.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "global_bundle_adjustment.hpp"
#include "inertial_ba_terms.hpp"
#include "inertial_initializer.hpp"
#include "orbgpu/slam/imu_preintegration.hpp"
#include "orbgpu/slam/map_point.hpp"

namespace orbgpu::slam::detail {

namespace {

// The inertial chain ending at `kf`, oldest first, cut where an interval has no measurements.
std::vector<KeyFrame*> chain_to(KeyFrame* kf) {
  std::vector<KeyFrame*> chain{kf};
  for (KeyFrame* k = kf; k->previous && k->imu_from_previous && !k->imu_from_previous->empty(); k = k->previous)
    chain.push_back(k->previous);
  std::reverse(chain.begin(), chain.end());
  return chain;
}

double seconds(std::int64_t ns) { return static_cast<double>(ns) * 1e-9; }

bool chain_turns_steadily(KeyFrame* kf) {
  std::vector<const ImuPreintegration*> intervals;
  for (KeyFrame* k : chain_to(kf))
    if (k->previous && k->imu_from_previous && !k->imu_from_previous->empty()) intervals.push_back(k->imu_from_previous.get());
  return InertialBaTerms::turns_steadily(intervals);
}

}  // namespace

InertialMapping::InertialMapping(Map& map, Tracker& tracker, LocalMapper& mapper, const SlamConfig& config)
    : map_(map), tracker_(tracker), mapper_(mapper), config_(config) {}

void InertialMapping::reset() {
  initialized_ = false;
  refinements_ = 0;
  rebase_pending_ = false;
  last_wait_reason_.clear();
  mapper_.set_inertial_ba(false, config_.inertial_window);
}

void InertialMapping::restore(std::int64_t initialized_at_ns, int refinements) {
  initialized_ = true;
  initialized_at_ns_ = initialized_at_ns;
  refinements_ = refinements;
  // The last keyframe made (the greatest id) is of the recording whose clock the saved
  // initialization time is on, also where the map was itself extended from a loaded one.
  const std::int64_t newest = map_.keyframes().empty() ? initialized_at_ns : (*map_.keyframes().rbegin())->timestamp_ns;
  elapsed_at_load_ns_ = std::max<std::int64_t>(0, newest - initialized_at_ns);
  rebase_pending_ = true;
  mapper_.set_inertial_ba(true, config_.inertial_window);
  record(initialized_at_ns, "restored", "the loaded map's IMU initialization (" + std::to_string(refinements) + " refinements)");
}

std::vector<InertialEvent> InertialMapping::events() const {
  std::lock_guard<std::mutex> lock(events_mutex_);
  return events_;
}

void InertialMapping::record(std::int64_t t, const std::string& kind, const std::string& detail) {
  std::lock_guard<std::mutex> lock(events_mutex_);
  events_.push_back({t, kind, detail});
}

void InertialMapping::on_keyframe(KeyFrame* kf) {
  if (kf->bad) return;
  if (rebase_pending_) {
    initialized_at_ns_ = kf->timestamp_ns - elapsed_at_load_ns_;
    rebase_pending_ = false;
  }
  if (!initialized_) {
    initialize(kf, false);
    return;
  }
  // ORB-SLAM3 refines the initialization twice, 5 s and 15 s after it.
  constexpr double kRefineAfter[] = {5.0, 15.0};
  if (refinements_ < 2 && seconds(kf->timestamp_ns - initialized_at_ns_) >= kRefineAfter[refinements_]) {
    ++refinements_;
    initialize(kf, true);
  }
}

bool InertialMapping::initialize(KeyFrame* kf, bool refinement) {
  if (refinement && config_.refinement_visual_ba_iterations > 0 && chain_turns_steadily(kf)) {
    // Since the initialization, inertial local BA has bent the keyframe poses to its gyro-bias
    // estimate, so a refinement on those poses confirms that estimate. The young stereo map's
    // attitudes, which the first estimate rests on, drift (loop seed 3: 1.5 mrad/s about the
    // horizontal over its first 3 s; the same keyframes 0.0 once later observations refined
    // them), and under a steady turn local BA holds that error (InertialBaTerms). Elsewhere the
    // gyro bias is free in local BA and the BA cost accuracy (drone seed 122: 0.37 -> 0.56 cm).
    GlobalBaSnapshot snapshot = gather_global_ba(map_, UINT64_MAX);
    snapshot.inertial.reset();
    apply_global_ba(map_, snapshot, solve_global_ba(snapshot, config_.refinement_visual_ba_iterations, nullptr));
  }
  const std::vector<KeyFrame*> chain = chain_to(kf);
  const Rigid3& T_bc = kf->ctx->imu.T_bc;
  InertialInitInput input;
  input.T_bc = T_bc;
  for (std::size_t k = 0; k < chain.size(); ++k) {
    input.T_cw.push_back(chain[k]->T_cw);
    if (k > 0) input.preintegrations.push_back(chain[k]->imu_from_previous.get());
  }
  if (refinement) input.prior_bias = kf->nav.bias;
  InertialInitOptions options;
  options.min_keyframes = config_.init_min_keyframes;
  options.min_span_s = config_.init_min_span_s;
  options.min_rotation_rad = config_.init_min_rotation_rad;
  if (refinement) {
    // The first solve's tight accelerometer prior (ORB-SLAM3's) holds the bias near zero while
    // the motion cannot tell it from tilt; with seconds more of rotation the data can, so the
    // refinements only keep the biases within their expected range (0.1 rad/s, 0.1 m/s^2).
    options.gyro_prior_information = 1e2;
    options.accel_prior_information = 1e2;
  }
  InertialInitResult result;
  if (chain.size() < 2) {
    result.message = "1 keyframe in the inertial chain";
  } else {
    result = initialize_inertial(input, options);
  }
  if (!result.success) {
    const std::string why = result.message.empty() ? result.excitation.reason : result.message;
    if (refinement) {
      record(kf->timestamp_ns, "failed", "refinement " + std::to_string(refinements_) + ": " + why);
    } else if (why != last_wait_reason_) {
      last_wait_reason_ = why;
      record(kf->timestamp_ns, "waiting", why);
    }
    return false;
  }

  // Rotate the whole map into the gravity-aligned world.
  const Rigid3 T_gw = gravity_aligned_from_visual(result.R_wg);
  const Rigid3 T_wg = T_gw.inverse();
  for (KeyFrame* k : map_.keyframes()) k->T_cw = k->T_cw * T_wg;
  for (MapPoint* p : map_.points()) {
    p->position = T_gw * p->position;
    p->normal = T_gw.R * p->normal;
  }
  for (std::size_t k = 0; k < chain.size(); ++k) {
    KeyFrame* c = chain[k];
    c->nav.v_wb = T_gw.R * result.velocities[k];
    c->nav.bias = result.bias;
    set_body_pose(c->nav, c->T_cw, T_bc);
    c->has_nav = true;
    if (c->imu_from_previous && !c->imu_from_previous->empty()) c->imu_from_previous->reintegrate(result.bias);
  }
  map_.bump_epoch();
  tracker_.on_world_changed(T_gw, result.bias, chain.back());
  mapper_.set_inertial_ba(true, config_.inertial_window);

  std::ostringstream what;
  const Eigen::Vector3d g_visual = result.R_wg * Eigen::Vector3d(0, 0, -1);
  what.precision(4);
  what << chain.size() << " keyframes over " << result.excitation.span_s << " s, rotation "
       << result.excitation.rotation_rad << " rad; gravity in the " << (refinement ? "previous" : "visual")
       << " world (" << g_visual.x() << ", " << g_visual.y() << ", " << g_visual.z() << "), gyro bias ("
       << result.bias.gyro.x() << ", " << result.bias.gyro.y() << ", " << result.bias.gyro.z() << ") rad/s, accel bias ("
       << result.bias.accel.x() << ", " << result.bias.accel.y() << ", " << result.bias.accel.z() << ") m/s^2, normalized cost "
       << result.normalized_cost;
  if (!refinement) {
    initialized_ = true;
    initialized_at_ns_ = kf->timestamp_ns;
  }
  record(kf->timestamp_ns, refinement ? "refined" : "initialized", what.str());
  return true;
}

}  // namespace orbgpu::slam::detail
