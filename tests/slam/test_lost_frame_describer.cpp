// LostFrameDescriber (threaded CNN relocalization): the description runs on its own thread while
// the caller goes on; one image at a time, a newer image replaces a waiting one; each result is
// taken once; errors reach the caller; cancel() and destruction with a description in flight.
#include "lost_frame_describer.hpp"

#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

namespace orbgpu::slam::detail {
namespace {

using namespace std::chrono_literals;
constexpr auto kPatience = 10s;  // a wait this long means a hang

// A stand-in for the network: the descriptor of an image is {its first pixel}; calls on a held
// gate wait until it opens (or kPatience passes: then the gate counts as not opened); the pixel
// value `failing` throws.
class ScriptedNetwork {
 public:
  std::vector<float> describe(const cv::Mat& image) {
    const int value = image.at<unsigned char>(0, 0);
    std::unique_lock<std::mutex> lock(mutex_);
    started_.push_back(value);
    threads_.push_back(std::this_thread::get_id());
    changed_.notify_all();
    if (!changed_.wait_for(lock, kPatience, [this] { return open_; })) gate_timed_out_ = true;
    finished_.push_back(value);
    changed_.notify_all();
    if (value == failing_) throw std::runtime_error("the network failed on image " + std::to_string(value));
    return {static_cast<float>(value)};
  }
  LostFrameDescriber::Describe function() {
    return [this](const cv::Mat& image) { return describe(image); };
  }
  void hold() { set_open(false); }
  void open() { set_open(true); }
  void fail_on(int value) {
    std::lock_guard<std::mutex> lock(mutex_);
    failing_ = value;
  }
  // Whether n calls have started (finished) within kPatience.
  bool wait_started(std::size_t n) { return wait_count(started_, n); }
  bool wait_finished(std::size_t n) { return wait_count(finished_, n); }
  std::vector<int> started() {
    std::lock_guard<std::mutex> lock(mutex_);
    return started_;
  }
  std::vector<std::thread::id> threads() {
    std::lock_guard<std::mutex> lock(mutex_);
    return threads_;
  }
  bool gate_timed_out() {
    std::lock_guard<std::mutex> lock(mutex_);
    return gate_timed_out_;
  }

 private:
  void set_open(bool open) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      open_ = open;
    }
    changed_.notify_all();
  }
  bool wait_count(const std::vector<int>& calls, std::size_t n) {
    std::unique_lock<std::mutex> lock(mutex_);
    return changed_.wait_for(lock, kPatience, [&] { return calls.size() >= n; });
  }

  std::mutex mutex_;
  std::condition_variable changed_;
  bool open_ = true, gate_timed_out_ = false;
  int failing_ = -1;
  std::vector<int> started_, finished_;
  std::vector<std::thread::id> threads_;
};

cv::Mat image_of(int value) { return cv::Mat(4, 6, CV_8UC1, cv::Scalar(value)); }

// take() until it gives a descriptor (kPatience at most).
std::optional<std::vector<float>> take_within(LostFrameDescriber& describer) {
  const auto until = std::chrono::steady_clock::now() + kPatience;
  while (std::chrono::steady_clock::now() < until) {
    if (auto d = describer.take()) return d;
    std::this_thread::sleep_for(1ms);
  }
  return std::nullopt;
}

// The descriptors take() gives until it gives {value} (kPatience at most), by their value.
std::vector<int> taken_until(LostFrameDescriber& describer, int value) {
  std::vector<int> taken;
  while (taken.empty() || taken.back() != value) {
    const auto d = take_within(describer);
    if (!d) break;
    EXPECT_EQ(d->size(), 1u);
    taken.push_back(static_cast<int>(d->at(0)));
  }
  return taken;
}

TEST(LostFrameDescriber, DescribesOnItsOwnThreadWhileTheCallerGoesOn) {
  ScriptedNetwork network;
  network.hold();
  LostFrameDescriber describer(network.function());
  describer.submit(image_of(1));
  ASSERT_TRUE(network.wait_started(1));
  // The network is held: the caller is not.
  for (int i = 0; i < 20; ++i) EXPECT_FALSE(describer.take().has_value());
  describer.submit(image_of(2));
  network.open();
  const std::vector<int> taken = taken_until(describer, 2);
  // Image 1's descriptor may be taken before image 2's is ready, or be replaced by it.
  EXPECT_TRUE(taken == std::vector<int>{2} || taken == (std::vector<int>{1, 2})) << ::testing::PrintToString(taken);
  EXPECT_EQ(network.started(), (std::vector<int>{1, 2}));
  for (const std::thread::id id : network.threads()) EXPECT_NE(id, std::this_thread::get_id());
  EXPECT_FALSE(network.gate_timed_out());
}

TEST(LostFrameDescriber, ANewerImageReplacesTheWaitingOne) {
  ScriptedNetwork network;
  network.hold();
  LostFrameDescriber describer(network.function());
  describer.submit(image_of(1));
  ASSERT_TRUE(network.wait_started(1));
  for (int v = 2; v <= 5; ++v) describer.submit(image_of(v));
  network.open();
  const std::vector<int> taken = taken_until(describer, 5);
  EXPECT_TRUE(taken == std::vector<int>{5} || taken == (std::vector<int>{1, 5})) << ::testing::PrintToString(taken);
  // Nothing else waited: a further image is the third call.
  describer.submit(image_of(6));
  EXPECT_EQ(taken_until(describer, 6), std::vector<int>{6});
  EXPECT_EQ(network.started(), (std::vector<int>{1, 5, 6}));
}

TEST(LostFrameDescriber, EachDescriptorIsTakenOnce) {
  ScriptedNetwork network;
  LostFrameDescriber describer(network.function());
  EXPECT_FALSE(describer.take().has_value()) << "nothing submitted";
  describer.submit(image_of(7));
  EXPECT_EQ(take_within(describer), std::vector<float>{7.0f});
  EXPECT_FALSE(describer.take().has_value());
}

TEST(LostFrameDescriber, AnErrorOfTheNetworkIsRethrownOnTheCallersThreadOnce) {
  ScriptedNetwork network;
  network.fail_on(9);
  LostFrameDescriber describer(network.function());
  describer.submit(image_of(9));
  ASSERT_TRUE(network.wait_finished(1));
  bool thrown = false;
  const auto until = std::chrono::steady_clock::now() + kPatience;
  while (!thrown && std::chrono::steady_clock::now() < until) {
    try {
      EXPECT_FALSE(describer.take().has_value());
      std::this_thread::sleep_for(1ms);
    } catch (const std::runtime_error& e) {
      thrown = true;
      EXPECT_STREQ(e.what(), "the network failed on image 9");
    }
  }
  ASSERT_TRUE(thrown);
  EXPECT_FALSE(describer.take().has_value()) << "rethrown once";
  // The worker goes on.
  describer.submit(image_of(10));
  EXPECT_EQ(take_within(describer), std::vector<float>{10.0f});
}

TEST(LostFrameDescriber, CancelDropsTheWaitingImageAndTheResultInFlight) {
  ScriptedNetwork network;
  network.hold();
  LostFrameDescriber describer(network.function());
  describer.submit(image_of(1));
  ASSERT_TRUE(network.wait_started(1));
  describer.submit(image_of(2));
  describer.cancel();
  network.open();
  ASSERT_TRUE(network.wait_finished(1));
  describer.submit(image_of(3));
  EXPECT_EQ(taken_until(describer, 3), std::vector<int>{3}) << "image 1's result was dropped";
  EXPECT_EQ(network.started(), (std::vector<int>{1, 3})) << "image 2 was dropped";
  EXPECT_FALSE(describer.take().has_value());
}

TEST(LostFrameDescriber, CancelKeepsAnErrorForTheCaller) {
  ScriptedNetwork network;
  network.hold();
  network.fail_on(4);
  LostFrameDescriber describer(network.function());
  describer.submit(image_of(4));
  ASSERT_TRUE(network.wait_started(1));
  describer.cancel();
  network.open();
  ASSERT_TRUE(network.wait_finished(1));
  describer.submit(image_of(5));  // its result comes after the error is stored
  ASSERT_TRUE(network.wait_finished(2));
  EXPECT_THROW(describer.take(), std::runtime_error);
}

TEST(LostFrameDescriber, DestructionWaitsForTheDescriptionInFlightAndDropsTheWaitingImage) {
  ScriptedNetwork network;
  network.hold();
  network.fail_on(1);  // its error has nobody to reach: discarded, not thrown from the destructor
  std::thread opener;
  {
    LostFrameDescriber describer(network.function());
    describer.submit(image_of(1));
    ASSERT_TRUE(network.wait_started(1));
    describer.submit(image_of(2));
    opener = std::thread([&] {
      std::this_thread::sleep_for(50ms);
      network.open();
    });
  }
  opener.join();
  EXPECT_TRUE(network.wait_finished(1));
  EXPECT_EQ(network.started(), std::vector<int>{1});
  EXPECT_FALSE(network.gate_timed_out());
}

TEST(LostFrameDescriber, BadArgumentsAreErrors) {
  EXPECT_THROW(LostFrameDescriber(LostFrameDescriber::Describe{}), std::invalid_argument);
  ScriptedNetwork network;
  LostFrameDescriber describer(network.function());
  EXPECT_THROW(describer.submit(cv::Mat()), std::invalid_argument);
}

}  // namespace
}  // namespace orbgpu::slam::detail
