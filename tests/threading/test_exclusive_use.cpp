// The in-use guard (src/common/exclusive_use.hpp): a second call while one is inside the object
// throws std::logic_error and leaves the first call's hold intact.
#include <atomic>
#include <future>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "common/exclusive_use.hpp"

namespace orbgpu {
namespace {

TEST(ExclusiveUse, SecondScopeThrowsALogicErrorNamingTheObject) {
  const ExclusiveUse use("orbgpu::Extractor");
  const ExclusiveUse::Scope first(use);
  try {
    const ExclusiveUse::Scope second(use);
    FAIL() << "a second scope was allowed";
  } catch (const std::logic_error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("orbgpu::Extractor used from two threads at once"), std::string::npos)
        << message;
    EXPECT_NE(message.find("docs/threading.md"), std::string::npos) << message;
  }
}

TEST(ExclusiveUse, ARefusedScopeDoesNotReleaseTheHolder) {
  const ExclusiveUse use("object");
  const ExclusiveUse::Scope first(use);
  EXPECT_THROW(ExclusiveUse::Scope{use}, std::logic_error);
  EXPECT_THROW(ExclusiveUse::Scope{use}, std::logic_error);  // still held by `first`
}

TEST(ExclusiveUse, ReleasedWhenTheScopeEndsEvenByAnException) {
  const ExclusiveUse use("object");
  { const ExclusiveUse::Scope one(use); }
  EXPECT_NO_THROW(ExclusiveUse::Scope{use});
  try {
    const ExclusiveUse::Scope throwing(use);
    throw std::runtime_error("a failing call");
  } catch (const std::runtime_error&) {
  }
  EXPECT_NO_THROW(ExclusiveUse::Scope{use});
}

TEST(ExclusiveUse, AnotherThreadIsRefusedWhileOneHoldsIt) {
  const ExclusiveUse use("object");
  std::promise<void> held, release;
  std::thread holder([&] {
    const ExclusiveUse::Scope scope(use);
    held.set_value();
    release.get_future().wait();
  });
  held.get_future().wait();
  auto attempt = std::async(std::launch::async, [&] {
    try {
      const ExclusiveUse::Scope scope(use);
      return std::string("allowed");
    } catch (const std::logic_error&) {
      return std::string("refused");
    }
  });
  EXPECT_EQ(attempt.get(), "refused");
  release.set_value();
  holder.join();
  EXPECT_NO_THROW(ExclusiveUse::Scope{use});  // free again once the holder returned
}

TEST(ExclusiveUse, TakingTurnsFromManyThreadsIsAllowed) {
  const ExclusiveUse use("object");
  std::atomic<int> inside{0}, overlaps{0}, refused{0}, done{0};
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&] {
      for (int i = 0; i < 2000; ++i) {
        try {
          const ExclusiveUse::Scope scope(use);
          if (inside.fetch_add(1) != 0) ++overlaps;
          inside.fetch_sub(1);
          ++done;
        } catch (const std::logic_error&) {
          ++refused;
        }
      }
    });
  }
  for (std::thread& thread : threads) thread.join();
  EXPECT_EQ(overlaps.load(), 0);  // the guard never lets two in
  EXPECT_EQ(done.load() + refused.load(), 8000);
  EXPECT_GT(done.load(), 0);
}

}  // namespace
}  // namespace orbgpu
