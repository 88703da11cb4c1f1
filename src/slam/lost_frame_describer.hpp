#pragma once
// Threaded runs with --place-recognition cnn: the CNN descriptor of a lost frame's left image on a
// worker thread, so that tracking goes on with the next frames meanwhile (on a CPU the network
// takes hundreds of milliseconds a frame). One image is described at a time and at most one waits:
// a newer image replaces the waiting one, so the work never piles up behind a slow network. The
// finished descriptor serves the relocalization of the frame tracked when it is taken, a few frames
// later (the place has not changed in that time).
#include <cstdint>
#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include <opencv2/core.hpp>

namespace orbgpu::slam::detail {

class LostFrameDescriber {
 public:
  using Describe = std::function<std::vector<float>(const cv::Mat&)>;

  // `describe` runs on the worker thread, one call at a time. Throws std::invalid_argument when
  // it is empty.
  explicit LostFrameDescriber(Describe describe);
  // Drops a waiting image and waits for the description in flight, if any (its result and any
  // error it throws are discarded).
  ~LostFrameDescriber();
  LostFrameDescriber(const LostFrameDescriber&) = delete;
  LostFrameDescriber& operator=(const LostFrameDescriber&) = delete;

  // Queues `image` for description (the describer keeps it: pass a copy of a buffer the caller
  // reuses), replacing an image that waits. Throws std::invalid_argument for an empty image.
  void submit(cv::Mat image);
  // The descriptor finished since the last take(), if any; each is returned once. Rethrows, once,
  // what `describe` threw (the worker goes on with the next image).
  std::optional<std::vector<float>> take();
  // Forgets the waiting image, a finished descriptor and the result of the description in flight
  // (tracking recovered, or a new map began); an error thrown meanwhile is still rethrown by take().
  void cancel();

 private:
  void run();

  const Describe describe_;
  std::mutex mutex_;
  std::condition_variable wake_;
  cv::Mat waiting_;                           // empty when none waits
  std::optional<std::vector<float>> ready_;   // finished, not taken yet
  std::exception_ptr error_;                  // thrown by describe_, not rethrown yet
  std::uint64_t generation_ = 0;              // cancel() moves on: older results are dropped
  bool finish_ = false;
  std::thread worker_;  // last: it starts once the members it uses exist
};

}  // namespace orbgpu::slam::detail
