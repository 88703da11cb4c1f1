#pragma once
// A cheap guard against using one object from two threads at once (docs/threading.md): every
// public call holds a Scope; a second Scope while one is held throws std::logic_error instead of
// letting the two calls corrupt each other's buffers. One atomic exchange per call.
#include <atomic>
#include <stdexcept>
#include <string>

namespace orbgpu {

class ExclusiveUse {
 public:
  // `what` names the object in the error, e.g. "orbgpu::Extractor".
  explicit ExclusiveUse(const char* what) : what_(what) {}
  ExclusiveUse(const ExclusiveUse&) = delete;
  ExclusiveUse& operator=(const ExclusiveUse&) = delete;

  class Scope {
   public:
    // Throws std::logic_error when another Scope of `use` is alive (another thread is inside a
    // call, or a call re-entered the object).
    explicit Scope(const ExclusiveUse& use) : use_(use) {
      if (use_.busy_.exchange(true, std::memory_order_acquire)) {
        throw std::logic_error(std::string(use_.what_) +
                               " used from two threads at once; it is not thread-safe: give "
                               "each thread its own (docs/threading.md)");
      }
    }
    ~Scope() { use_.busy_.store(false, std::memory_order_release); }
    Scope(const Scope&) = delete;
    Scope& operator=(const Scope&) = delete;

   private:
    const ExclusiveUse& use_;
  };

 private:
  const char* what_;
  mutable std::atomic<bool> busy_{false};
};

}  // namespace orbgpu
