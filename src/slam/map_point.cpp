#include "orbgpu/slam/map_point.hpp"

#include <algorithm>
#include <climits>
#include <cmath>
#include <vector>

#include "orbgpu/slam/descriptor.hpp"
#include "orbgpu/slam/keyframe.hpp"

namespace orbgpu::slam {

MapPoint::MapPoint(std::uint64_t id_, const Eigen::Vector3d& pos, KeyFrame* ref, cv::Mat desc)
    : id(id_), position(pos), descriptor(std::move(desc)), reference(ref), first_kf_id(ref ? ref->id : 0) {}

void MapPoint::add_observation(KeyFrame* kf, int index) {
  if (obs_.count(kf)) return;
  obs_.emplace(kf, index);
  n_obs_ += kf->features->u_right[static_cast<std::size_t>(index)] >= 0 ? 2 : 1;
}

void MapPoint::erase_observation(KeyFrame* kf) {
  const auto it = obs_.find(kf);
  if (it == obs_.end()) return;
  n_obs_ -= kf->features->u_right[static_cast<std::size_t>(it->second)] >= 0 ? 2 : 1;
  obs_.erase(it);
  if (reference == kf && !obs_.empty()) reference = obs_.begin()->first;
  if (n_obs_ <= 2) set_bad();
}

bool MapPoint::is_in(const KeyFrame* kf) const { return obs_.count(const_cast<KeyFrame*>(kf)) != 0; }

int MapPoint::index_in(const KeyFrame* kf) const {
  const auto it = obs_.find(const_cast<KeyFrame*>(kf));
  return it == obs_.end() ? -1 : it->second;
}

void MapPoint::set_bad() {
  bad = true;
  const auto obs = std::move(obs_);
  obs_.clear();
  n_obs_ = 0;
  for (const auto& [kf, index] : obs) kf->erase_point(index);
}

void MapPoint::replace(MapPoint* other) {
  if (other == this || other == nullptr) return;
  const auto obs = std::move(obs_);
  obs_.clear();
  n_obs_ = 0;
  bad = true;
  replaced_by = other;
  for (const auto& [kf, index] : obs) {
    if (!other->is_in(kf)) {
      kf->points[static_cast<std::size_t>(index)] = other;
      other->add_observation(kf, index);
    } else {
      kf->erase_point(index);
    }
  }
  other->found += found;
  other->visible += visible;
  other->compute_distinctive_descriptor();
}

MapPoint* MapPoint::resolve() {
  MapPoint* p = this;
  for (int guard = 0; p->replaced_by != nullptr && guard < 1000; ++guard) p = p->replaced_by;
  return p;
}

void MapPoint::compute_distinctive_descriptor() {
  std::vector<const unsigned char*> descs;
  for (const auto& [kf, index] : obs_)
    if (!kf->bad) descs.push_back(kf->features->descriptor(index));
  const std::size_t n = descs.size();
  if (n == 0) return;
  std::vector<int> dist(n * n, 0);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) dist[i * n + j] = dist[j * n + i] = descriptor_distance(descs[i], descs[j]);
  int best_median = INT_MAX;
  std::size_t best = 0;
  std::vector<int> row(n);
  for (std::size_t i = 0; i < n; ++i) {
    std::copy(dist.begin() + static_cast<long>(i * n), dist.begin() + static_cast<long>((i + 1) * n), row.begin());
    std::sort(row.begin(), row.end());
    const int median = row[(n - 1) / 2];
    if (median < best_median) {
      best_median = median;
      best = i;
    }
  }
  descriptor = cv::Mat(1, 32, CV_8U);
  std::copy(descs[best], descs[best] + 32, descriptor.ptr<unsigned char>(0));
}

void MapPoint::update_normal_and_depth(const ScaleTables& scales) {
  if (obs_.empty() || reference == nullptr) return;
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  int count = 0;
  for (const auto& [kf, index] : obs_) {
    const Eigen::Vector3d d = position - kf->T_cw.centre();
    n += d / d.norm();
    ++count;
  }
  normal = n / count;
  const int ref_index = index_in(reference);
  if (ref_index < 0) return;
  const double dist = (position - reference->T_cw.centre()).norm();
  const int level = reference->features->keys[static_cast<std::size_t>(ref_index)].octave;
  max_distance = dist * scales.scale_factors[static_cast<std::size_t>(level)];
  min_distance = max_distance / scales.scale_factors.back();
}

int MapPoint::predict_scale(double distance, const ScaleTables& scales, double log_scale_factor) const {
  const double ratio = max_distance / distance;
  int level = static_cast<int>(std::ceil(std::log(ratio) / log_scale_factor));
  return std::clamp(level, 0, scales.levels() - 1);
}

}  // namespace orbgpu::slam
