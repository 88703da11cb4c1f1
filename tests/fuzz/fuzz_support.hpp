#pragma once
// Shared pieces of the libFuzzer harnesses (tests/fuzz/README.md).
//
// Each harness defines `int orbgpu::fuzz::<name>(const std::uint8_t*, std::size_t)` and ends
// with ORBGPU_FUZZ_ENTRY(<name>). Built with ORBGPU_FUZZ_MAIN (the fuzz_<name> programs) the
// macro adds libFuzzer's entry point; built without it (orbgpu_fuzz_regression_tests) the same
// function replays the committed corpora under GoogleTest.
//
// A harness returns normally for inputs a parser accepts or rejects with its documented
// exception; anything else (a crash, a sanitizer report, another exception type, a broken
// invariant) aborts and is a finding.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <string_view>

namespace orbgpu::fuzz {

// Reports a broken invariant and aborts, so that libFuzzer keeps the input.
[[noreturn]] inline void fail(const std::string& what) {
  std::fprintf(stderr, "orbgpu fuzz: %s\n", what.c_str());
  std::fflush(stderr);
  std::abort();
}

inline void check(bool ok, const char* what) {
  if (!ok) fail(what);
}

// A private scratch directory (under $TMPDIR or /tmp) for harnesses whose parsers take paths;
// created once per process, removed at exit. Files in it are overwritten on every input.
class ScratchDir {
 public:
  static const std::filesystem::path& path();
  // Writes `bytes` to <scratch>/<name> and returns the file's path.
  static std::filesystem::path write(const std::string& name, std::string_view bytes);
};

// Takes bytes off the front of a fuzz input; reads past the end give zeros.
class ByteReader {
 public:
  ByteReader(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}

  std::uint8_t byte() { return pos_ < size_ ? data_[pos_++] : 0; }
  std::uint16_t u16() {
    const std::uint16_t lo = byte();
    return static_cast<std::uint16_t>(lo | (byte() << 8));
  }
  // The bytes not taken yet.
  std::string_view rest() const {
    return {reinterpret_cast<const char*>(data_ + pos_), size_ - pos_};
  }
  std::size_t remaining() const { return size_ - pos_; }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
};

}  // namespace orbgpu::fuzz

#ifdef ORBGPU_FUZZ_MAIN
#define ORBGPU_FUZZ_ENTRY(name)                                                      \
  extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) { \
    return ::orbgpu::fuzz::name(data, size);                                          \
  }
#else
#define ORBGPU_FUZZ_ENTRY(name)
#endif
