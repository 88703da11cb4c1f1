#pragma once
// A tiny CNN global descriptor the SLAM tests write as an .orbnet file: the gray image resized to
// 48 x 72, averaged over 4 x 4 cells, each cell minus the mean of its 3 x 3 neighbourhood (a
// fixed convolution), flattened and L2-normalized: a "tiny image" of local contrast, enough to
// tell the places of a synthetic sequence apart.
#include <filesystem>

#include "orbgpu/vpr/network.hpp"

namespace orbgpu::slam::testing {

inline vpr::Network tiny_vpr_network() {
  vpr::Network net;
  net.name = "tiny_contrast";
  net.input = {1, 48, 72};
  vpr::Layer pool;
  pool.op = vpr::LayerOp::AveragePool;
  pool.inputs = {0};
  pool.window.kernel_h = pool.window.kernel_w = 4;
  pool.window.stride_h = pool.window.stride_w = 4;
  net.layers.push_back(pool);
  vpr::Layer contrast;
  contrast.op = vpr::LayerOp::Conv;
  contrast.inputs = {1};
  contrast.window.kernel_h = contrast.window.kernel_w = 3;
  contrast.window.pad_top = contrast.window.pad_left = contrast.window.pad_bottom = contrast.window.pad_right = 1;
  contrast.weights.assign(9, -1.0f / 9.0f);
  contrast.weights[4] += 1.0f;
  contrast.bias = {0.0f};
  net.layers.push_back(contrast);
  vpr::Layer flatten;
  flatten.op = vpr::LayerOp::Flatten;
  flatten.inputs = {2};
  net.layers.push_back(flatten);
  vpr::Layer normalize;
  normalize.op = vpr::LayerOp::L2Normalize;
  normalize.inputs = {3};
  normalize.eps = 1e-12f;
  net.layers.push_back(normalize);
  return net;
}

inline void write_tiny_vpr_model(const std::filesystem::path& file) { vpr::save_network(tiny_vpr_network(), file); }

}  // namespace orbgpu::slam::testing
