// Helpers shared by the ggcnn backend tests: random weights, synthetic inputs, and an
// asymmetric-padding model.
#pragma once

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "ggcnn/architectures.h"
#include "ggcnn/network_model.h"

namespace ggcnn::testing {

// He-style uniform weights so activations stay O(1) through the ReLUs.
inline void randomize_weights(NetworkModel& m, unsigned seed) {
  std::mt19937 rng(seed);
  auto fill = [&rng](Layer& l) {
    if (l.weights.empty()) return;
    double fan_in = static_cast<double>(l.in_channels) * l.kernel * l.kernel;
    if (l.kind == LayerKind::conv_transpose) fan_in /= static_cast<double>(l.stride * l.stride);
    const float b = static_cast<float>(std::sqrt(6.0 / fan_in));
    std::uniform_real_distribution<float> u(-b, b), ub(-0.1f, 0.1f);
    for (float& w : l.weights) w = u(rng);
    for (float& v : l.bias) v = ub(rng);
  };
  for (Layer& l : m.trunk) fill(l);
  for (Layer& l : m.heads) fill(l);
}

// A smooth depth bump on a tilted plane, mean-subtracted and clipped to +-1 like
// GG-CNN's pre-processing.
inline std::vector<float> depth_bump(int n) {
  std::vector<float> d(static_cast<std::size_t>(n) * static_cast<std::size_t>(n));
  double mean = 0.0;
  for (int y = 0; y < n; ++y) {
    for (int x = 0; x < n; ++x) {
      const double u = (x - 0.45 * n) / (0.12 * n), v = (y - 0.55 * n) / (0.08 * n);
      const double z = 0.7 + 0.0004 * x - 0.05 * std::exp(-0.5 * (u * u + v * v));
      d[static_cast<std::size_t>(y * n + x)] = static_cast<float>(z);
      mean += z;
    }
  }
  mean /= static_cast<double>(d.size());
  for (float& v : d) v = std::clamp(static_cast<float>(v - mean), -1.0f, 1.0f);
  return d;
}

inline std::vector<float> random_input(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  std::vector<float> d(static_cast<std::size_t>(n) * static_cast<std::size_t>(n));
  for (float& v : d) v = u(rng);
  return d;
}

inline Layer layer(LayerKind kind, int in, int out, int k, int s, int pad_before, int pad_after,
                   int dilation = 1, int out_pad = 0) {
  Layer l;
  l.kind = kind;
  l.name = "layer" + std::to_string(in) + "_" + std::to_string(out) + "_" + std::to_string(k);
  l.in_channels = in;
  l.out_channels = out;
  l.kernel = k;
  l.stride = s;
  l.dilation = dilation;
  l.pad_top = l.pad_left = pad_before;
  l.pad_bottom = l.pad_right = pad_after;
  l.output_pad_bottom = l.output_pad_right = out_pad;
  l.relu = true;
  l.weights.assign(weight_count(l), 0.0f);
  l.bias.assign(static_cast<std::size_t>(out), 0.0f);
  return l;
}

// Asymmetric ("Keras same"-like) padding everywhere, a dilated conv, pooling,
// upsampling, and stride-2/3 transposed convs with asymmetric crops; 40x40 in and out.
inline NetworkModel asymmetric_model() {
  NetworkModel m;
  m.input_size = 40;
  Layer pool;
  pool.kind = LayerKind::max_pool;
  pool.name = "pool";
  pool.pool_size = pool.stride = 2;
  Layer up;
  up.kind = LayerKind::upsample_bilinear_align_corners;
  up.name = "up";
  up.scale = 2;
  Layer t3 = layer(LayerKind::conv_transpose, 8, 16, 5, 3, 1, 3, 1, 1);  // 7 -> 20
  t3.pad_left = 2;  // columns: crop 2 left, 2 right
  t3.pad_right = 2;
  m.trunk = {
      layer(LayerKind::conv, 1, 16, 4, 2, 1, 2),                  // 40 -> 20
      layer(LayerKind::conv, 16, 16, 2, 1, 0, 2, 2),              // dilated, 20 -> 20
      pool,                                                       // 20 -> 10
      up,                                                         // 10 -> 20
      layer(LayerKind::conv, 16, 8, 3, 3, 1, 0),                  // 20 -> 7
      t3,                                                         // 7 -> 20
      layer(LayerKind::conv_transpose, 16, 8, 5, 2, 2, 1, 1, 1),  // 20 -> 41
  };
  for (int h = 0; h < 4; ++h) {
    Layer head = layer(LayerKind::conv, 8, 1, 2, 1, 0, 0);  // 41 -> 40
    head.relu = false;
    m.heads[static_cast<std::size_t>(h)] = head;
  }
  return m;
}

}  // namespace ggcnn::testing
