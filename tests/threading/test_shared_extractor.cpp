// One Extractor used from two threads at once breaks the threading contract; the CPU backends
// then fail clearly (std::logic_error from the in-use guard) and never return corrupted output.
#include <atomic>
#include <chrono>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#ifdef ORBGPU_WITH_CUDA
#include "orbgpu/cuda_extractor.hpp"
#endif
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

// Two threads call `extract(frame)` on one object with a big and a small frame until the guard
// has refused a few calls (or 60 s pass), then checks the tally: refusals naming `what`, never
// another result than the single-thread one, and the object intact afterwards.
template <class Extract>
void expect_refused_never_corrupted(Extract extract, const char* what) {
  const cv::Mat big = textured_frame(1241, 376, 5);
  const cv::Mat small = textured_frame(160, 120, 6);
  const std::string expected_big = extract(big), expected_small = extract(small);
  Tally tally;
  std::atomic<bool> stop{false};
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  const auto worker = [&](const cv::Mat& frame, const std::string& expected) {
    while (!stop.load()) {
      classify([&] { return extract(frame); }, expected, tally);
      if ((tally.refused.load() >= 3 && tally.exact.load() >= 2) || std::chrono::steady_clock::now() > deadline)
        stop = true;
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
  EXPECT_NE(tally.refusal.find(std::string(what) + " used from two threads at once"), std::string::npos)
      << tally.refusal;
  EXPECT_EQ(extract(big), expected_big) << "a refusal harmed the object";
}

class SharedExtractor : public ::testing::TestWithParam<Backend> {};

void skip_without_device(Backend backend) {
  if (backend == Backend::Cuda && !cuda_available()) GTEST_SKIP() << "no CUDA device present";
}

TEST_P(SharedExtractor, ConcurrentCallsAreRefusedNeverCorrupted) {
  skip_without_device(GetParam());
  if (::testing::Test::IsSkipped()) return;
  Extractor shared({}, GetParam());
  expect_refused_never_corrupted(
      [&](const cv::Mat& frame) { return format_dump(shared.extract(frame, {0, 1000}), frame.size()); },
      "orbgpu::Extractor");
}

TEST_P(SharedExtractor, TakingTurnsUnderALockIsFine) {
  skip_without_device(GetParam());
  if (::testing::Test::IsSkipped()) return;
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

// CudaExtractor's own calls hold its guard too; extract() holds it across submit and collect.
#ifdef ORBGPU_WITH_CUDA
TEST(SharedCudaExtractor, ConcurrentCallsAreRefusedNeverCorrupted) {
  if (!cuda_available()) GTEST_SKIP() << "no CUDA device present";
  CudaExtractor shared{ExtractorConfig{}};
  expect_refused_never_corrupted(
      [&](const cv::Mat& frame) { return format_dump(shared.extract(frame, {0, 1000}), frame.size()); },
      "orbgpu::CudaExtractor");
}
#else
TEST(SharedCudaExtractor, ConcurrentCallsAreRefusedNeverCorrupted) {
  GTEST_SKIP() << "orbgpu built without CUDA: CudaExtractor does not exist in this build";
}
#endif

INSTANTIATE_TEST_SUITE_P(Backends, SharedExtractor,
                         ::testing::Values(Backend::Reference, Backend::Portable, Backend::Cuda),
                         [](const ::testing::TestParamInfo<Backend>& info) {
                           return to_string(info.param);
                         });

}  // namespace
}  // namespace orbgpu::test
