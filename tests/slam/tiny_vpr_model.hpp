#pragma once
// A tiny CNN global descriptor the SLAM tests write as an .orbnet file: the gray image resized to
// 48 x 72, averaged over 4 x 4 cells, each cell minus the mean of its 3 x 3 neighbourhood (a
// fixed convolution), flattened and L2-normalized: a "tiny image" of local contrast, enough to
// tell the places of a synthetic sequence apart; and images of random blocks it tells apart.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include <opencv2/core.hpp>

#include "orbgpu/vpr/global_descriptor.hpp"
#include "orbgpu/vpr/network.hpp"

namespace orbgpu::slam::testing {

// Layer makers for the test networks: each reads the output of the layer before it.
namespace layers {

// A network of the 48 x 72 gray image, without layers yet.
inline vpr::Network gray_48x72(const std::string& name) {
  vpr::Network net;
  net.name = name;
  net.input = {1, 48, 72};
  return net;
}

// Appends `layer`, reading the network's newest tensor (the input when it has no layer yet).
inline void append(vpr::Network& net, vpr::Layer layer) {
  layer.inputs = {static_cast<int>(net.layers.size())};
  net.layers.push_back(std::move(layer));
}

inline vpr::Layer of(vpr::LayerOp op) {
  vpr::Layer layer;
  layer.op = op;
  return layer;
}

// The mean over cells of cell x cell pixels.
inline vpr::Layer average_pool(int cell) {
  vpr::Layer pool = of(vpr::LayerOp::AveragePool);
  pool.window.kernel_h = pool.window.kernel_w = cell;
  pool.window.stride_h = pool.window.stride_w = cell;
  return pool;
}

inline vpr::Layer flatten() { return of(vpr::LayerOp::Flatten); }

inline vpr::Layer l2_normalize() {
  vpr::Layer normalize = of(vpr::LayerOp::L2Normalize);
  normalize.eps = 1e-12f;
  return normalize;
}

}  // namespace layers

inline vpr::Network tiny_vpr_network() {
  vpr::Network net = layers::gray_48x72("tiny_contrast");
  layers::append(net, layers::average_pool(4));
  // Each cell minus the mean of its 3 x 3 neighbourhood.
  vpr::Layer contrast = layers::of(vpr::LayerOp::Conv);
  contrast.window.kernel_h = contrast.window.kernel_w = 3;
  contrast.window.pad_top = contrast.window.pad_left = contrast.window.pad_bottom = contrast.window.pad_right = 1;
  contrast.weights.assign(9, -1.0f / 9.0f);
  contrast.weights[4] += 1.0f;
  contrast.bias = {0.0f};
  layers::append(net, contrast);
  layers::append(net, layers::flatten());
  layers::append(net, layers::l2_normalize());
  return net;
}

inline void write_tiny_vpr_model(const std::filesystem::path& file) { vpr::save_network(tiny_vpr_network(), file); }

// A smoother one: the gray image resized to 48 x 72, averaged over 12 x 12 cells, flattened and
// L2-normalized (a 4 x 6 thumbnail). Views a few frames apart keep a cosine above the gate's
// 0.75 (on orbgpu-synth's handheld preset about 0.88 for views 12 frames apart, against about
// 0.2 with the contrast network), as a lost frame's descriptor needs to find the last keyframes.
inline vpr::Network thumbnail_vpr_network() {
  vpr::Network net = layers::gray_48x72("tiny_thumbnail");
  layers::append(net, layers::average_pool(12));
  layers::append(net, layers::flatten());
  layers::append(net, layers::l2_normalize());
  return net;
}

inline void write_thumbnail_vpr_model(const std::filesystem::path& file) {
  vpr::save_network(thumbnail_vpr_network(), file);
}

// The tiny network on the CPU, through the file format (which computes the layers' shapes).
inline std::unique_ptr<vpr::GlobalDescriptor> tiny_vpr_descriptor() {
  return vpr::make_global_descriptor(vpr::parse_network(vpr::encode_network(tiny_vpr_network()), "tiny"),
                                     vpr::DescriptorBackend::Cpu);
}

// A 96 x 144 image of random 8 x 8 blocks (the place `seed`), plus per-pixel noise.
inline cv::Mat blocks_image(std::uint32_t seed, std::mt19937& noise_rng) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> level(20, 235);
  std::normal_distribution<double> noise(0.0, 2.0);
  cv::Mat image(96, 144, CV_8UC1);
  std::vector<int> cells(12 * 18);
  for (int& c : cells) c = level(rng);
  for (int y = 0; y < image.rows; ++y)
    for (int x = 0; x < image.cols; ++x)
      image.at<unsigned char>(y, x) =
          cv::saturate_cast<unsigned char>(cells[static_cast<std::size_t>((y / 8) * 18 + x / 8)] + noise(noise_rng));
  return image;
}

}  // namespace orbgpu::slam::testing
