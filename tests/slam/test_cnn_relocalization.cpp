// SlamSystem with --place-recognition cnn on a synthetic stereo scene: the camera maps a wall of
// points, the features drop out for a few frames (lost), then return; the lost frames' CNN
// descriptors are computed before the tracking thread takes the map's lock (sequential), or on a
// thread of their own while tracking goes on (threaded), and the retriever's candidates place the
// track in the same map again.
#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <random>
#include <stdexcept>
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

// A room of points around a camera that turns on the spot, kTurn a frame, and a vocabulary
// trained on the points' descriptors.
struct Room {
  explicit Room(unsigned seed) : rng(seed) {
    context = *testing::make_context();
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
  }
  static Rigid3 pose_at(double yaw) { return Rigid3{so3_exp({0, yaw, 0}), {0, 0, 0}}; }
  static SlamConfig config(bool sequential) {
    SlamConfig config;
    config.sequential = sequential;
    config.init_min_points = 100;  // a sparse room: its close points run out, and keyframes are made
    return config;
  }
  // The stereo features of the camera at T_cw seeing `points`.
  StereoFeatures features(const std::vector<testing::ObservedPoint>& points, const Rigid3& T_cw,
                          const FrameContext& ctx) {
    std::vector<int> index_of;
    return stereo_features(*testing::observe(points, T_cw, ctx, 0.3, rng, index_of));
  }

  std::mt19937 rng;
  FrameContext context;
  std::vector<testing::ObservedPoint> wall;
};

// The camera turns in the room; its features are gone for kDropout frames (lost), then it comes
// back where it was 5 frames before the loss.
DropoutRun run_dropout(unsigned seed) {
  Room room(seed);
  auto probe = std::make_unique<LockProbingDescriptor>();
  LockProbingDescriptor& probed = *probe;
  SlamSystem system(room.context, Room::config(true), testing::tiny_vpr_descriptor(), std::move(probe));
  probed.watch(system.map_mutex());

  DropoutRun out;
  std::mt19937 noise(seed + 1);
  int frame = 0;
  const auto feed = [&](const Rigid3& T_cw, bool dark) {
    StereoFeatures features = room.features(room.wall, T_cw, *system.context());
    if (dark) features = StereoFeatures{};
    const cv::Mat image = dark ? cv::Mat(96, 144, CV_8UC1, cv::Scalar(0)) : testing::blocks_image(7, noise);
    out.reports.push_back(system.process(50'000'000LL * (frame + 1), std::move(features), {}, image));
    ++frame;
  };
  for (int k = 0; k < kMapped; ++k) feed(Room::pose_at(kTurn * k), false);
  for (int k = 0; k < kDropout; ++k) feed(Room::pose_at(kTurn * kMapped), true);
  for (int k = 0; k < kBack; ++k) feed(Room::pose_at(kTurn * (kMapped - 5 + k)), false);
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

// Threaded runs.

// What a HeldDescriptor did, shared with the test (the system owns the descriptor).
class DescriberGate {
 public:
  static constexpr auto kPatience = std::chrono::seconds(10);  // a wait this long means a hang

  void hold() { set_open(false); }
  void open() { set_open(true); }
  // Called by the descriptor: waits while held (kPatience at most: then it counts as timed out).
  void pass() {
    std::unique_lock<std::mutex> lock(mutex_);
    ++started_;
    threads_.push_back(std::this_thread::get_id());
    changed_.notify_all();
    if (!changed_.wait_for(lock, kPatience, [this] { return open_; })) timed_out_ = true;
  }
  void done() {
    std::lock_guard<std::mutex> lock(mutex_);
    ++finished_;
    changed_.notify_all();
  }
  bool wait_started(int n) {
    std::unique_lock<std::mutex> lock(mutex_);
    return changed_.wait_for(lock, kPatience, [&] { return started_ >= n; });
  }
  int started() {
    std::lock_guard<std::mutex> lock(mutex_);
    return started_;
  }
  int finished() {
    std::lock_guard<std::mutex> lock(mutex_);
    return finished_;
  }
  std::vector<std::thread::id> threads() {
    std::lock_guard<std::mutex> lock(mutex_);
    return threads_;
  }
  bool timed_out() {
    std::lock_guard<std::mutex> lock(mutex_);
    return timed_out_;
  }

 private:
  void set_open(bool open) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      open_ = open;
    }
    changed_.notify_all();
  }
  std::mutex mutex_;
  std::condition_variable changed_;
  bool open_ = true, timed_out_ = false;
  int started_ = 0, finished_ = 0;
  std::vector<std::thread::id> threads_;
};

// Not a std::exception: the loop closer does not catch it as a network error.
struct ForeignError {};

// The tiny network behind a gate the test holds and opens; or, failing, it throws instead
// (Foreign: on its first call only).
enum class Failure { None, Network, Foreign };
class HeldDescriptor : public vpr::GlobalDescriptor {
 public:
  HeldDescriptor(std::shared_ptr<DescriberGate> gate, Failure failure) : gate_(std::move(gate)), failure_(failure) {}
  std::vector<float> describe(const cv::Mat& gray) override {
    gate_->pass();
    struct Done {
      DescriberGate& gate;
      ~Done() { gate.done(); }
    } done{*gate_};
    if (failure_ == Failure::Network) throw std::runtime_error("the test network failed");
    if (failure_ == Failure::Foreign && !foreign_thrown_) {
      foreign_thrown_ = true;
      throw ForeignError{};
    }
    return inner_->describe(gray);
  }
  int dimension() const override { return inner_->dimension(); }
  std::string name() const override { return inner_->name(); }

 private:
  std::shared_ptr<DescriberGate> gate_;
  Failure failure_;
  bool foreign_thrown_ = false;  // Foreign: the first call throws, the later ones describe
  std::unique_ptr<vpr::GlobalDescriptor> inner_ = testing::tiny_vpr_descriptor();
};

constexpr int kAway = 6;  // lost frames elsewhere (features the map does not know)

// A threaded system in the room with a HeldDescriptor for lost frames; frames_ count from 0.
struct ThreadedRoom {
  explicit ThreadedRoom(unsigned seed, Failure failure = Failure::None)
      : room(seed),
        gate(std::make_shared<DescriberGate>()),
        system(room.context, Room::config(false), testing::tiny_vpr_descriptor(),
               std::make_unique<HeldDescriptor>(gate, failure)),
        noise(seed + 1) {
    std::mt19937 rng(seed + 2);
    for (const auto& x : testing::random_scene(150, rng, room.context.camera))
      elsewhere.push_back({x, testing::random_descriptor(rng), 0, 0});
  }
  enum class View { Room, Dark, Elsewhere };
  FrameReport feed(const Rigid3& T_cw, View view) {
    StereoFeatures features;
    if (view != View::Dark) features = room.features(view == View::Room ? room.wall : elsewhere, T_cw, *system.context());
    const cv::Mat image = view == View::Dark ? cv::Mat(96, 144, CV_8UC1, cv::Scalar(0)) : testing::blocks_image(7, noise);
    return system.process(50'000'000LL * (++frames), std::move(features), {}, image);
  }
  // Frames 0 .. kMapped - 1 mapped, local mapping and loop closing done with them, then the dark ones.
  void map_then_lose() {
    for (int k = 0; k < kMapped; ++k) ASSERT_EQ(feed(Room::pose_at(kTurn * k), View::Room).state, TrackingState::Ok) << k;
    system.flush();  // the retriever holds the keyframes (a lost frame is described only then)
    for (int k = 0; k < kDropout; ++k) feed(Room::pose_at(kTurn * kMapped), View::Dark);
  }

  Room room;
  std::shared_ptr<DescriberGate> gate;
  SlamSystem system;
  std::mt19937 noise;
  std::vector<testing::ObservedPoint> elsewhere;
  std::int64_t frames = 0;
};

TEST(CnnRelocalization, ThreadedTrackingGoesOnWhileALostFrameIsDescribedAndRelocalizesAfterwards) {
  ThreadedRoom r(3);
  ASSERT_NO_FATAL_FAILURE(r.map_then_lose());
  r.gate->hold();
  // Lost elsewhere: each frame is tracked (relocalization fails) while the first one's
  // description waits at the gate; the later ones replace each other, none queues up.
  for (int k = 0; k < kAway; ++k) {
    EXPECT_EQ(r.feed(Rigid3{}, ThreadedRoom::View::Elsewhere).state, TrackingState::Relocalizing) << k;
    if (k == 0) ASSERT_TRUE(r.gate->wait_started(1)) << "the lost frame is described";
  }
  EXPECT_EQ(r.gate->started(), 1);
  EXPECT_EQ(r.gate->finished(), 0);
  EXPECT_EQ(r.system.loop_closing_stats().retriever.relocalization_queries, 0) << "no descriptor yet";
  r.gate->open();
  // The descriptor, once finished, reaches the relocalization of a later lost frame.
  int frames_after_release = 0;
  while (r.system.loop_closing_stats().retriever.relocalization_queries == 0 && frames_after_release < 40) {
    EXPECT_EQ(r.feed(Rigid3{}, ThreadedRoom::View::Elsewhere).state, TrackingState::Relocalizing);
    ++frames_after_release;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  EXPECT_GE(r.system.loop_closing_stats().retriever.relocalization_queries, 1);
  // Back in the mapped room: relocalized in the same map and tracked from then on.
  int relocalized_at = -1;
  for (int k = 0; k < kBack; ++k) {
    const FrameReport report = r.feed(Room::pose_at(kTurn * (kMapped - 5 + k)), ThreadedRoom::View::Room);
    if (report.relocalized && relocalized_at < 0) relocalized_at = k;
    if (relocalized_at >= 0) EXPECT_EQ(report.state, TrackingState::Ok) << k;
    EXPECT_FALSE(report.new_map) << k;
  }
  EXPECT_EQ(relocalized_at, 0) << "the first frame back";
  r.system.flush();
  EXPECT_EQ(r.system.maps(), 1);
  const RetrieverStats s = r.system.loop_closing_stats().retriever;
  EXPECT_GE(s.relocalization_candidates, 1) << "the retriever offered the keyframes of the same image";
  EXPECT_EQ(s.descriptor_errors, 0);
  EXPECT_FALSE(r.gate->timed_out()) << "the test opened the gate: tracking did not wait for it";
  for (const std::thread::id id : r.gate->threads()) EXPECT_NE(id, std::this_thread::get_id());
}

// The dark frames have no features, and the first frame back is relocalized by BoW's
// candidates at once: nothing is left to describe.
TEST(CnnRelocalization, ThreadedAFrameRelocalizedAtOnceIsNotDescribed) {
  ThreadedRoom r(3);
  ASSERT_NO_FATAL_FAILURE(r.map_then_lose());
  EXPECT_TRUE(r.feed(Room::pose_at(kTurn * (kMapped - 5)), ThreadedRoom::View::Room).relocalized);
  r.system.flush();
  EXPECT_EQ(r.gate->started(), 0);
}

TEST(CnnRelocalization, ThreadedShutdownWithADescriptionInFlight) {
  auto gate = std::make_shared<DescriberGate>();
  std::thread opener;
  {
    ThreadedRoom r(3);
    gate = r.gate;
    ASSERT_NO_FATAL_FAILURE(r.map_then_lose());
    r.gate->hold();
    r.feed(Rigid3{}, ThreadedRoom::View::Elsewhere);
    ASSERT_TRUE(r.gate->wait_started(1));
    r.feed(Rigid3{}, ThreadedRoom::View::Elsewhere);  // waits behind it
    // An error of the caller's meanwhile leaves the system usable and destructible.
    EXPECT_THROW(r.system.process(1, StereoFeatures{}), std::invalid_argument);
    opener = std::thread([gate] {
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
      gate->open();
    });
  }  // waits for the description in flight
  opener.join();
  // The waiting image is dropped once the describer stops (LostFrameDescriber's tests), unless the
  // gate opened before the system's destruction reached it.
  EXPECT_LE(gate->started(), 2);
  EXPECT_EQ(gate->finished(), gate->started()) << "no description left running";
  EXPECT_FALSE(gate->timed_out());
}

// As sequential: a network that throws costs the frame its descriptor (counted), not the run.
TEST(CnnRelocalization, ThreadedNetworkErrorsAreCountedAndTheRunGoesOn) {
  ThreadedRoom r(3, Failure::Network);
  ASSERT_NO_FATAL_FAILURE(r.map_then_lose());
  for (int k = 0; k < 3; ++k) r.feed(Rigid3{}, ThreadedRoom::View::Elsewhere);
  const auto until = std::chrono::steady_clock::now() + DescriberGate::kPatience;
  while (r.system.loop_closing_stats().retriever.descriptor_errors == 0 && std::chrono::steady_clock::now() < until)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  int relocalized = 0;
  for (int k = 0; k < kBack; ++k)
    relocalized += r.feed(Room::pose_at(kTurn * (kMapped - 5 + k)), ThreadedRoom::View::Room).relocalized ? 1 : 0;
  r.system.flush();
  EXPECT_EQ(relocalized, 1) << "by BoW's candidates";
  EXPECT_EQ(r.system.maps(), 1);
  const RetrieverStats s = r.system.loop_closing_stats().retriever;
  EXPECT_GE(s.descriptor_errors, 1);
  EXPECT_EQ(s.first_descriptor_error, "the test network failed");
  EXPECT_EQ(s.relocalization_queries, 0);
}

// What escapes the describer's thread is thrown on the tracking thread, by a later process().
TEST(CnnRelocalization, ThreadedAnErrorEscapingTheDescriberIsThrownByProcess) {
  ThreadedRoom r(3, Failure::Foreign);
  ASSERT_NO_FATAL_FAILURE(r.map_then_lose());
  int thrown = 0, frames = 0;
  for (; thrown == 0 && frames < 200; ++frames) {
    try {
      r.feed(Rigid3{}, ThreadedRoom::View::Elsewhere);
    } catch (const ForeignError&) {
      ++thrown;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  EXPECT_EQ(thrown, 1) << "in " << frames << " frames";
  EXPECT_GE(frames, 2) << "not by the frame that handed its image over";
  // Thrown once, and the frame was not tracked: the system goes on and relocalizes.
  int relocalized = 0;
  for (int k = 0; k < kBack; ++k) {
    FrameReport report;
    EXPECT_NO_THROW(report = r.feed(Room::pose_at(kTurn * (kMapped - 5 + k)), ThreadedRoom::View::Room)) << k;
    relocalized += report.relocalized ? 1 : 0;
  }
  EXPECT_EQ(relocalized, 1);
  r.system.flush();
  EXPECT_EQ(r.system.maps(), 1);
}

}  // namespace
}  // namespace orbgpu::slam
