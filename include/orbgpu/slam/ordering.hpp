#pragma once
// Map objects are ordered by their creation id, never by address, so that every iteration over
// keyframes and map points is the same run to run (determinism of --sequential).
namespace orbgpu::slam {

template <class T>
struct ById {
  bool operator()(const T* a, const T* b) const { return a->id < b->id; }
};

}  // namespace orbgpu::slam
