#include <gtest/gtest.h>

#include "orbgpu/slam/keyframe_decision.hpp"

namespace orbgpu::slam {
namespace {

// A frame tracked well, shortly after the last keyframe, local mapping busy.
KeyFrameDecisionInput well_tracked() {
  KeyFrameDecisionInput in;
  in.frame_id = 105;
  in.last_keyframe_frame_id = 100;
  in.max_frames = 20;
  in.local_mapping_idle = false;
  in.queued_keyframes = 0;
  in.map_keyframes = 10;
  in.inliers = 400;
  in.reference_tracked = 450;
  in.tracked_close = 300;
  in.untracked_close = 50;
  return in;
}

TEST(KeyFrameDecision, NoKeyframeWhileTrackingIsStrongAndRecent) { EXPECT_FALSE(need_new_keyframe(well_tracked())); }

TEST(KeyFrameDecision, FewCloseMapPointsButManyNewCloseOnes) {
  auto in = well_tracked();
  in.tracked_close = 80;
  in.untracked_close = 120;
  EXPECT_TRUE(need_new_keyframe(in));
}

TEST(KeyFrameDecision, TrackedRatioBelowThreeQuartersNeedsTimeOrIdleMapping) {
  auto in = well_tracked();
  in.inliers = 300;  // 0.67 of the reference
  EXPECT_FALSE(need_new_keyframe(in));  // not due, mapping busy, not weak
  in.local_mapping_idle = true;
  EXPECT_TRUE(need_new_keyframe(in));
  in.local_mapping_idle = false;
  in.frame_id = 120;  // max_frames after the last keyframe
  EXPECT_TRUE(need_new_keyframe(in));
}

TEST(KeyFrameDecision, WeakTrackingInsertsEvenWhenMappingIsBusy) {
  auto in = well_tracked();
  in.inliers = 100;  // under a quarter of the reference
  EXPECT_TRUE(need_new_keyframe(in));
  in.queued_keyframes = 3;  // but not when the queue is full
  EXPECT_FALSE(need_new_keyframe(in));
}

TEST(KeyFrameDecision, TooFewInliersNeverMakeAKeyframe) {
  auto in = well_tracked();
  in.inliers = 15;
  in.local_mapping_idle = true;
  in.frame_id = 200;
  EXPECT_FALSE(need_new_keyframe(in));
}

TEST(KeyFrameDecision, EarlyMapUsesTheLowerRatio) {
  auto in = well_tracked();
  in.local_mapping_idle = true;
  in.map_keyframes = 1;
  in.inliers = 300;  // 0.67 >= 0.4
  EXPECT_FALSE(need_new_keyframe(in));
  in.inliers = 170;  // 0.38 < 0.4
  EXPECT_TRUE(need_new_keyframe(in));
}

}  // namespace
}  // namespace orbgpu::slam
