#include "lost_frame_describer.hpp"

#include <stdexcept>
#include <utility>

namespace orbgpu::slam::detail {

LostFrameDescriber::LostFrameDescriber(Describe describe) : describe_(std::move(describe)) {
  if (!describe_) throw std::invalid_argument("LostFrameDescriber: the describe function is empty");
  worker_ = std::thread([this] { run(); });
}

LostFrameDescriber::~LostFrameDescriber() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    finish_ = true;
  }
  wake_.notify_all();
  worker_.join();
}

void LostFrameDescriber::submit(cv::Mat image) {
  if (image.empty()) throw std::invalid_argument("LostFrameDescriber: the image is empty");
  {
    std::lock_guard<std::mutex> lock(mutex_);
    waiting_ = std::move(image);
  }
  wake_.notify_all();
}

std::optional<std::vector<float>> LostFrameDescriber::take() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
  return std::exchange(ready_, std::nullopt);
}

void LostFrameDescriber::cancel() {
  std::lock_guard<std::mutex> lock(mutex_);
  waiting_.release();
  ready_.reset();
  ++generation_;
}

void LostFrameDescriber::run() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    wake_.wait(lock, [this] { return finish_ || !waiting_.empty(); });
    if (finish_) return;
    const cv::Mat image = std::move(waiting_);
    waiting_.release();
    const std::uint64_t generation = generation_;
    lock.unlock();
    std::optional<std::vector<float>> descriptor;
    std::exception_ptr error;
    try {
      descriptor = describe_(image);
    } catch (...) {
      error = std::current_exception();
    }
    lock.lock();
    if (error && !error_) error_ = error;  // the first one: the caller sees it at its next take()
    if (descriptor && generation == generation_) ready_ = std::move(descriptor);
  }
}

}  // namespace orbgpu::slam::detail
