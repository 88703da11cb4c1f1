// The progress display of orbgpu-synth (tools/common ProgressDisplay with its text): a redrawn
// line on a terminal, a line per tenth in a log, nothing when off.
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "common/progress_display.hpp"
#include "synth/progress_text.hpp"

namespace orbgpu::synth {
namespace {

using tools::ProgressDisplay;

struct FileCloser {
  void operator()(std::FILE* file) const { std::fclose(file); }
};

// Runs 25 updates of 25 through a display in `mode` and returns what it wrote.
std::string output_of(ProgressDisplay::Mode mode) {
  const std::unique_ptr<std::FILE, FileCloser> file(std::tmpfile());
  if (!file) throw std::runtime_error("no temporary file");
  {
    ProgressDisplay display(mode, {0.1, 10}, file.get());
    for (std::size_t done = 1; done <= 25; ++done) {
      display.update(done, 25, [&](ProgressDisplay::Mode m, double elapsed_s) {
        const std::string text = progress_text(done, 25, "images", elapsed_s);
        return m == ProgressDisplay::Mode::log ? "orbgpu-synth: " + text : text;
      });
    }
  }
  std::rewind(file.get());
  std::string text;
  for (int c = std::fgetc(file.get()); c != EOF; c = std::fgetc(file.get())) {
    text += static_cast<char>(c);
  }
  return text;
}

std::size_t count(const std::string& text, const std::string& piece) {
  std::size_t n = 0;
  for (std::size_t at = text.find(piece); at != std::string::npos; at = text.find(piece, at + 1)) {
    ++n;
  }
  return n;
}

TEST(ProgressDisplay, LogModeWritesALinePerTenth) {
  const std::string log = output_of(ProgressDisplay::Mode::log);
  EXPECT_EQ(count(log, "\n"), 10u) << log;  // 10 tenths of 25 images
  EXPECT_EQ(count(log, "\r"), 0u);
  EXPECT_NE(log.find("orbgpu-synth: 3/25 images (12%)"), std::string::npos) << log;
  EXPECT_NE(log.find("orbgpu-synth: 25/25 images (100%)"), std::string::npos) << log;
  EXPECT_NE(log.find("s left"), std::string::npos) << log;
}

TEST(ProgressDisplay, TerminalModeRedrawsOneLineAndEndsIt) {
  const std::string line = output_of(ProgressDisplay::Mode::terminal);
  EXPECT_GE(count(line, "\r"), 2u) << "the first and the last update at least";
  EXPECT_EQ(count(line, "\n"), 1u) << "one line, ended once";
  EXPECT_NE(line.find("[##############################] 25/25 images (100%)"),
            std::string::npos)
      << line;
}

// An unknown total (orbgpu-agree on a video): no bar on a terminal; in a log the first update
// at once, then at most one line per log interval (10 s here, so no more within this test).
TEST(ProgressDisplay, UnknownTotalDrawsNoBarAndLogsTheFirstUpdate) {
  for (const ProgressDisplay::Mode mode : {ProgressDisplay::Mode::log, ProgressDisplay::Mode::terminal}) {
    const std::unique_ptr<std::FILE, FileCloser> file(std::tmpfile());
    ASSERT_TRUE(file);
    {
      ProgressDisplay display(mode, {0.0, 10}, file.get());
      for (std::size_t done = 1; done <= 5; ++done)
        display.update(done, std::nullopt, [&](ProgressDisplay::Mode, double) { return std::to_string(done) + " frames"; });
    }
    std::rewind(file.get());
    std::string text;
    for (int c = std::fgetc(file.get()); c != EOF; c = std::fgetc(file.get())) text += static_cast<char>(c);
    EXPECT_EQ(text.find("] "), std::string::npos) << text;  // no "[###...] " bar
    if (mode == ProgressDisplay::Mode::log) {
      EXPECT_EQ(text, "1 frames\n");
    } else {
      EXPECT_EQ(count(text, "\r"), 5u) << text;
      EXPECT_NE(text.find("\r5 frames"), std::string::npos) << text;
    }
  }
}

TEST(ProgressDisplay, KnownTotalOfZeroWritesNothing) {
  const std::unique_ptr<std::FILE, FileCloser> file(std::tmpfile());
  ASSERT_TRUE(file);
  {
    ProgressDisplay display(ProgressDisplay::Mode::log, {}, file.get());
    display.update(0, std::size_t{0}, [](ProgressDisplay::Mode, double) { return std::string("x"); });
  }
  EXPECT_EQ(std::ftell(file.get()), 0L);
}

TEST(ProgressDisplay, OffWritesNothing) {
  EXPECT_EQ(output_of(ProgressDisplay::Mode::off), "");
  EXPECT_EQ(ProgressDisplay::mode_for_stderr(false), ProgressDisplay::Mode::off);
}

}  // namespace
}  // namespace orbgpu::synth
