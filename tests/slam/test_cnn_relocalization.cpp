// SlamSystem with --place-recognition cnn on a synthetic stereo scene: the camera maps a wall of
// points, the features drop out for a few frames (lost), then return; the lost frames' CNN
// descriptors are computed before the tracking thread takes the map's lock, and the retriever's
// candidates place the track in the same map again.
#include <memory>
#include <mutex>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "orbgpu/place/vocabulary.hpp"
#include "orbgpu/slam/slam_system.hpp"
#include "slam_test_support.hpp"
#include "tiny_vpr_model.hpp"

namespace orbgpu::slam {
namespace {

constexpr int kMapped = 40, kDropout = 4, kBack = 10;
constexpr double kTurn = 0.04;  // rad a frame

// The tiny network; each call first checks from another thread that the map's mutex is free
// (the caller holds no lock on it).
class LockProbingDescriptor : public vpr::GlobalDescriptor {
 public:
  std::vector<float> describe(const cv::Mat& gray) override {
    ++calls_;
    if (watched_) {
      bool free = false;
      std::thread([&] {
        free = watched_->try_lock();
        if (free) watched_->unlock();
      }).join();
      under_lock_ += free ? 0 : 1;
    }
    return inner_->describe(gray);
  }
  int dimension() const override { return inner_->dimension(); }
  std::string name() const override { return inner_->name(); }

  void watch(std::mutex& m) { watched_ = &m; }
  int calls() const { return calls_; }
  int under_lock() const { return under_lock_; }

 private:
  std::unique_ptr<vpr::GlobalDescriptor> inner_ = testing::tiny_vpr_descriptor();
  std::mutex* watched_ = nullptr;
  int calls_ = 0, under_lock_ = 0;
};

StereoFeatures stereo_features(const FrameFeatures& f) {
  StereoFeatures out;
  out.left.keypoints = f.keys;
  out.left.descriptors = f.descriptors.clone();
  out.matches.u_right = f.u_right;
  out.matches.depth = f.depth;
  return out;
}

struct DropoutRun {
  std::vector<FrameReport> reports;
  LoopClosingStats stats;
  int maps = 0;
  int probe_calls = 0, probe_under_lock = 0;
};

// The camera turns on the spot, kTurn a frame, in a room of points; its features are gone
// for kDropout frames (lost), then it comes back where it was 5 frames before the loss.
DropoutRun run_dropout(unsigned seed) {
  const auto pose_at = [](double yaw) { return Rigid3{so3_exp({0, yaw, 0}), {0, 0, 0}}; };
  std::mt19937 rng(seed);
  FrameContext context = *testing::make_context();
  std::vector<testing::ObservedPoint> wall;
  std::uniform_int_distribution<int> octave(0, 2);
  // All around the path, so that new points come into view and keyframes are made.
  for (int part = 0; part < 16; ++part)
    for (const auto& x : testing::random_scene(30, rng, context.camera))
      wall.push_back({pose_at(kTurn * 4 * part).R.transpose() * (0.5 * x), testing::random_descriptor(rng), octave(rng), 0});
  std::vector<cv::Mat> descriptors;
  for (const auto& o : wall) descriptors.push_back(o.descriptor);
  place::TrainingParams params;
  params.branching = 10;
  params.depth = 3;
  context.vocabulary = std::make_shared<const place::Vocabulary>(place::Vocabulary::train(descriptors, params));

  SlamConfig config;
  config.sequential = true;
  config.init_min_points = 100;  // a sparse room: its close points run out, and keyframes are made
  auto probe = std::make_unique<LockProbingDescriptor>();
  LockProbingDescriptor& probed = *probe;
  SlamSystem system(context, config, testing::tiny_vpr_descriptor(), std::move(probe));
  probed.watch(system.map_mutex());

  DropoutRun out;
  std::mt19937 noise(seed + 1);
  int frame = 0;
  const auto feed = [&](const Rigid3& T_cw, bool dark) {
    std::vector<int> index_of;
    const auto f = testing::observe(wall, T_cw, *system.context(), 0.3, rng, index_of);
    const StereoFeatures features = dark ? StereoFeatures{} : stereo_features(*f);
    const cv::Mat image = dark ? cv::Mat(96, 144, CV_8UC1, cv::Scalar(0)) : testing::blocks_image(7, noise);
    out.reports.push_back(system.process(50'000'000LL * (frame + 1), features, {}, image));
    ++frame;
  };
  for (int k = 0; k < kMapped; ++k) feed(pose_at(kTurn * k), false);
  for (int k = 0; k < kDropout; ++k) feed(pose_at(kTurn * kMapped), true);
  for (int k = 0; k < kBack; ++k) feed(pose_at(kTurn * (kMapped - 5 + k)), false);
  system.flush();
  out.stats = system.loop_closing_stats();
  out.maps = system.maps();
  out.probe_calls = probed.calls();
  out.probe_under_lock = probed.under_lock();
  return out;
}

TEST(CnnRelocalization, TheLostFramesDescriptorIsComputedWithoutTheMapLock) {
  const DropoutRun r = run_dropout(3);
  EXPECT_GE(r.probe_calls, 1) << "the lost frames with features are described";
  EXPECT_EQ(r.probe_under_lock, 0) << "of " << r.probe_calls << " lost frames' descriptors";
}

TEST(CnnRelocalization, TheRetrieversCandidatesRelocalizeInTheSameMap) {
  const DropoutRun r = run_dropout(3);
  ASSERT_EQ(r.reports.size(), static_cast<std::size_t>(kMapped + kDropout + kBack));
  for (int i = 0; i < kMapped; ++i) ASSERT_EQ(r.reports[static_cast<std::size_t>(i)].state, TrackingState::Ok) << i;
  EXPECT_EQ(r.reports[kMapped].state, TrackingState::Lost);
  const int back = kMapped + kDropout;
  // The first frame back is relocalized, and tracked from then on, in the first map.
  EXPECT_TRUE(r.reports[static_cast<std::size_t>(back)].relocalized);
  for (int i = back; i < kMapped + kDropout + kBack; ++i) {
    EXPECT_EQ(r.reports[static_cast<std::size_t>(i)].state, TrackingState::Ok) << i;
    EXPECT_FALSE(r.reports[static_cast<std::size_t>(i)].new_map) << i;
  }
  EXPECT_EQ(r.maps, 1);
  const RetrieverStats& s = r.stats.retriever;
  EXPECT_GE(s.described, 3) << "keyframes before the loss";
  // The lost frames with features (not the dark ones) asked the retriever and got candidates.
  EXPECT_EQ(s.relocalization_queries, r.probe_calls);
  EXPECT_GE(s.relocalization_queries, 1);
  EXPECT_GE(s.relocalization_candidates, 1);
  EXPECT_EQ(s.descriptor_errors, 0);
}

TEST(CnnRelocalization, IsDeterministic) {
  const DropoutRun a = run_dropout(4), b = run_dropout(4);
  ASSERT_EQ(a.reports.size(), b.reports.size());
  for (std::size_t i = 0; i < a.reports.size(); ++i) {
    EXPECT_EQ(a.reports[i].state, b.reports[i].state) << i;
    EXPECT_EQ(a.reports[i].tracked_points, b.reports[i].tracked_points) << i;
    EXPECT_EQ(a.reports[i].relocalized, b.reports[i].relocalized) << i;
  }
  EXPECT_EQ(a.stats.retriever.relocalization_candidates, b.stats.retriever.relocalization_candidates);
}

}  // namespace
}  // namespace orbgpu::slam
