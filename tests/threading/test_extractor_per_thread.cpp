// The threading contract (docs/threading.md): N threads, each with its own Extractor (or
// CudaExtractor), give exactly the single-thread results, byte for byte, while running at the
// same time on frames of different sizes.
#include <algorithm>
#include <atomic>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "orbgpu/dump.hpp"
#include "orbgpu/extractor.hpp"
#include "threading_images.hpp"
#ifdef ORBGPU_WITH_CUDA
#include "orbgpu/cuda_extractor.hpp"
#endif

namespace orbgpu::test {
namespace {

constexpr int kThreads = 4;
constexpr int kRounds = 3;
constexpr const char* kNoCuda =
    "no usable CUDA device (or orbgpu built without CUDA): the Cuda half of the threading "
    "contract runs on the GPU machine";

// The golden dump text is exact: %.9g prints every float so that it reads back bit for bit.
std::string dump_of(const Features& f, const cv::Mat& image) { return format_dump(f, image.size()); }

// What one extractor on one thread gives for each frame, in the golden dump text.
template <typename MakeExtractor>
std::vector<std::string> single_thread(const std::vector<cv::Mat>& frames, MakeExtractor make) {
  auto extractor = make();
  std::vector<std::string> out;
  for (const cv::Mat& frame : frames) out.push_back(dump_of(extractor.extract(frame, {0, 1000}), frame));
  return out;
}

// Runs kThreads threads, each with its own extractor, each going through the frames kRounds
// times starting at a different frame; counts results that differ from `expected`.
template <typename MakeExtractor>
int mismatches_with_threads(const std::vector<cv::Mat>& frames,
                            const std::vector<std::string>& expected, MakeExtractor make) {
  std::atomic<int> mismatches{0};
  std::atomic<int> ready{0};
  std::vector<std::thread> threads;
  std::vector<std::string> errors(kThreads);
  for (int t = 0; t < kThreads; ++t) {
    threads.emplace_back([&, t] {
      try {
        auto extractor = make();
        ++ready;
        while (ready.load() < kThreads) std::this_thread::yield();  // start together
        for (int r = 0; r < kRounds; ++r) {
          for (std::size_t k = 0; k < frames.size(); ++k) {
            const std::size_t i = (k + static_cast<std::size_t>(t)) % frames.size();
            if (dump_of(extractor.extract(frames[i], {0, 1000}), frames[i]) != expected[i]) {
              ++mismatches;
            }
          }
        }
      } catch (const std::exception& e) {
        errors[static_cast<std::size_t>(t)] = e.what();
        ++ready;
        ++mismatches;
      }
    });
  }
  for (std::thread& thread : threads) thread.join();
  for (int t = 0; t < kThreads; ++t) {
    EXPECT_TRUE(errors[static_cast<std::size_t>(t)].empty()) << "thread " << t << ": " << errors[t];
  }
  return mismatches.load();
}

class ExtractorPerThread : public ::testing::TestWithParam<Backend> {};

TEST_P(ExtractorPerThread, GivesTheSingleThreadResultsByteForByte) {
  if (GetParam() == Backend::Cuda && !cuda_available()) GTEST_SKIP() << kNoCuda;
  const std::vector<cv::Mat> frames = threading_frames();
  const Backend backend = GetParam();
  const auto make = [backend] { return Extractor(ExtractorConfig{}, backend); };
  const std::vector<std::string> expected = single_thread(frames, make);
  for (std::size_t i = 0; i < 3; ++i) {  // the larger frames: a test that compares something
    EXPECT_GT(std::count(expected[i].begin(), expected[i].end(), '\n'), 100) << "frame " << i;
  }
  EXPECT_EQ(mismatches_with_threads(frames, expected, make), 0);
}

TEST_P(ExtractorPerThread, StereoPairsOnSeveralThreadsMatchOneThread) {
  if (GetParam() == Backend::Cuda && !cuda_available()) GTEST_SKIP() << kNoCuda;
  const std::vector<cv::Mat> frames = threading_frames();
  const cv::Mat& left = frames[0];
  cv::Mat right;
  cv::warpAffine(left, right, cv::Mat_<double>({2, 3}, {1, 0, -7, 0, 1, 0}), left.size());
  Extractor one({}, GetParam());
  const StereoFeatures expected = one.extract_stereo(left, right, {0, 0}, {0, 0});
  const std::string expected_left = dump_of(expected.left, left);
  const std::string expected_right = dump_of(expected.right, right);
  std::atomic<int> mismatches{0};
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t) {
    threads.emplace_back([&] {
      Extractor mine({}, GetParam());
      for (int r = 0; r < kRounds; ++r) {
        const StereoFeatures got = mine.extract_stereo(left, right, {0, 0}, {0, 0});
        if (dump_of(got.left, left) != expected_left || dump_of(got.right, right) != expected_right)
          ++mismatches;
      }
    });
  }
  for (std::thread& thread : threads) thread.join();
  EXPECT_EQ(mismatches.load(), 0);
}

INSTANTIATE_TEST_SUITE_P(Backends, ExtractorPerThread,
                         ::testing::Values(Backend::Reference, Backend::Portable, Backend::Cuda),
                         [](const ::testing::TestParamInfo<Backend>& info) {
                           return to_string(info.param);
                         });

#ifdef ORBGPU_WITH_CUDA
// CudaExtractor: one per thread, each with its own stream; the asynchronous submit/collect path
// too, with every thread's work in flight at the same time.
TEST(CudaExtractorPerThread, SubmitAndCollectOnSeveralThreadsMatchOneThread) {
  if (!cuda_available()) GTEST_SKIP() << kNoCuda;
  const std::vector<cv::Mat> frames = threading_frames();
  const std::vector<std::string> expected = single_thread(frames, [] { return CudaExtractor(); });
  std::atomic<int> mismatches{0};
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t) {
    threads.emplace_back([&, t] {
      CudaExtractor mine;
      for (int r = 0; r < kRounds; ++r) {
        for (std::size_t k = 0; k < frames.size(); ++k) {
          const std::size_t i = (k + static_cast<std::size_t>(t)) % frames.size();
          mine.submit(frames[i], {0, 1000});
          if (dump_of(mine.collect(), frames[i]) != expected[i]) ++mismatches;
        }
      }
    });
  }
  for (std::thread& thread : threads) thread.join();
  EXPECT_EQ(mismatches.load(), 0);
}
#else
TEST(CudaExtractorPerThread, SubmitAndCollectOnSeveralThreadsMatchOneThread) {
  GTEST_SKIP() << "orbgpu built without CUDA: CudaExtractor does not exist in this build";
}
#endif

}  // namespace
}  // namespace orbgpu::test
