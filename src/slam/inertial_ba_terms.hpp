#pragma once
// The inertial chain inside a bundle adjustment (ORB-SLAM3's local inertial BA): each keyframe
// with a navigation state adds its velocity and biases, and each pair of consecutive keyframes
// of the chain that are both in the adjustment adds the inertial residual of the IMU
// preintegrated between them and the bias random walk. Fixed keyframes keep their state fixed.
#include <vector>

#include "ba_terms.hpp"
#include "orbgpu/slam/imu_preintegration.hpp"
#include "orbgpu/slam/keyframe.hpp"

namespace orbgpu::slam::detail {

class InertialBaTerms final : public BaTerms {
 public:
  // Under the map lock: copies the states and the preintegrations of `keyframes`, of which the
  // first `optimized` are the adjustment's local keyframes (their velocities and biases are
  // optimized, even where the pose is fixed). With `hold_root_gyro_bias` (local BA), a map's
  // root keeps its gyro bias, the IMU initialization's estimate, where the window reaches it
  // and turns steadily (the intervals' body rates: their RMS deviation from the mean rate under
  // kSteadyTurnRatio of it), where a horizontal gyro-bias error and an accel-bias error explain
  // the IMU alike. Turning about one axis at a varying rate does not count (handheld).
  InertialBaTerms(const std::vector<BaKeyFrame>& keyframes, int optimized, const Rigid3& T_bc, bool hold_root_gyro_bias = false);
  BundleProblem::Capacity capacity() const override { return {0, 0, 9 * states_.size()}; }
  void add(BundleProblem& problem, const std::vector<BaKeyFrame>& keyframes, const std::vector<int>& pose_of) override;
  void read(BundleProblem& problem) override;
  void apply() override;
  int links() const { return static_cast<int>(links_.size()); }
  // Whether the body turns steadily over these intervals (the test above).
  static bool turns_steadily(const std::vector<const ImuPreintegration*>& intervals);
  // The raw gyro's 10 half-second intervals, 1-25 s into the accuracy sequences, measure loop
  // 0.09-0.24, handheld 0.21-4.9 (seed 111: 0.47-4.9; 0.5-3.8 in its first 5 s), drone >= 2. The
  // rotation scatter's second axis against its first (the test before) put handheld 111
  // (0.06-0.19, the axis within 12 deg of vertical) with the loop (0.05-0.18).
  static constexpr double kSteadyTurnRatio = 0.35;

 private:
  struct State {
    int slot;  // into the adjustment's keyframes
    KeyFrame* kf;
    NavState nav;
    bool fixed;
    bool gyro_bias_fixed;
    int v = -1, bg = -1, ba = -1;  // blocks of the current problem
  };
  struct Link {
    int i, j;  // into states_
    ImuPreintegration preintegration;
  };

  std::vector<State> states_;
  std::vector<Link> links_;
  Rigid3 T_bc_;
};

}  // namespace orbgpu::slam::detail
