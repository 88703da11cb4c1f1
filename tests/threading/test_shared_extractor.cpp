// One Extractor used from two threads at once breaks the threading contract; the CPU backends
// then fail clearly (std::logic_error from the in-use guard) and never return corrupted output.
#include <atomic>
#include <chrono>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "orbgpu/dump.hpp"
#include "orbgpu/extractor.hpp"
#include "threading_images.hpp"

namespace orbgpu::test {
namespace {

struct Tally {
  std::atomic<int> exact{0}, corrupted{0}, refused{0}, other{0};
  std::string refusal;  // the first refusal's message (written once, by the thread that won)
  std::atomic<bool> have_refusal{false};
};

// Calls `extract` and sorts the outcome: the single-thread result, something else, a refusal.
template <typename F>
void classify(F&& extract, const std::string& expected, Tally& tally) {
  try {
    if (extract() == expected) {
      ++tally.exact;
    } else {
      ++tally.corrupted;
    }
  } catch (const std::logic_error& e) {
    if (!tally.have_refusal.exchange(true)) tally.refusal = e.what();
    ++tally.refused;
  } catch (...) {
    ++tally.other;
  }
}

class SharedExtractor : public ::testing::TestWithParam<Backend> {};

TEST_P(SharedExtractor, ConcurrentCallsAreRefusedNeverCorrupted) {
  const cv::Mat big = textured_frame(1241, 376, 5);
  const cv::Mat small = textured_frame(160, 120, 6);
  Extractor shared({}, GetParam());
  const std::string expected_big = format_dump(shared.extract(big, {0, 1000}), big.size());
  const std::string expected_small = format_dump(shared.extract(small, {0, 1000}), small.size());

  Tally tally;
  std::atomic<bool> stop{false};
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  const auto worker = [&](const cv::Mat& frame, const std::string& expected) {
    while (!stop.load()) {
      classify([&] { return format_dump(shared.extract(frame, {0, 1000}), frame.size()); },
               expected, tally);
      if ((tally.refused.load() >= 3 && tally.exact.load() >= 2) ||
          std::chrono::steady_clock::now() > deadline) {
        stop = true;
      }
    }
  };
  std::thread a(worker, std::cref(big), std::cref(expected_big));
  std::thread b(worker, std::cref(small), std::cref(expected_small));
  a.join();
  b.join();

  EXPECT_EQ(tally.corrupted.load(), 0) << "a call returned output that is not the single-thread one";
  EXPECT_EQ(tally.other.load(), 0) << "a call failed with something other than std::logic_error";
  ASSERT_GE(tally.refused.load(), 1) << "no overlapping call within 60 s (" << tally.exact.load()
                                     << " calls ran alone)";
  EXPECT_NE(tally.refusal.find("orbgpu::Extractor used from two threads at once"), std::string::npos)
      << tally.refusal;
  // Refusals leave the extractor intact.
  EXPECT_EQ(format_dump(shared.extract(big, {0, 1000}), big.size()), expected_big);
}

TEST_P(SharedExtractor, TakingTurnsUnderALockIsFine) {
  const std::vector<cv::Mat> frames = threading_frames();
  Extractor reference_run({}, GetParam());
  std::vector<std::string> expected;
  for (const cv::Mat& f : frames) expected.push_back(format_dump(reference_run.extract(f, {0, 1000}), f.size()));
  Extractor shared({}, GetParam());
  std::mutex lock;
  Tally tally;
  std::vector<std::thread> threads;
  for (int t = 0; t < 3; ++t) {
    threads.emplace_back([&, t] {
      for (std::size_t k = 0; k < frames.size(); ++k) {
        const std::size_t i = (k + static_cast<std::size_t>(t)) % frames.size();
        classify(
            [&] {
              const std::lock_guard<std::mutex> hold(lock);
              return format_dump(shared.extract(frames[i], {0, 1000}), frames[i].size());
            },
            expected[i], tally);
      }
    });
  }
  for (std::thread& thread : threads) thread.join();
  EXPECT_EQ(tally.exact.load(), 3 * static_cast<int>(frames.size()));
  EXPECT_EQ(tally.refused.load() + tally.corrupted.load() + tally.other.load(), 0);
}

// The Cuda backend's calls have no guard yet (docs/reliability.md, "in-use guard"): sharing a
// Cuda extractor stays undefined, so it is not exercised here.
INSTANTIATE_TEST_SUITE_P(CpuBackends, SharedExtractor,
                         ::testing::Values(Backend::Reference, Backend::Portable),
                         [](const ::testing::TestParamInfo<Backend>& info) {
                           return to_string(info.param);
                         });

}  // namespace
}  // namespace orbgpu::test
