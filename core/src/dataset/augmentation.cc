#include "ggtwin/dataset/augmentation.h"

#include <algorithm>
#include <cmath>

namespace ggtwin::dataset {

std::uint64_t mix_bits(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

Augmentation random_augmentation(std::uint64_t seed, std::uint64_t epoch, std::uint64_t index) {
  const std::uint64_t a = mix_bits(mix_bits(mix_bits(seed) ^ epoch) ^ index);
  const std::uint64_t b = mix_bits(a);
  Augmentation aug;
  aug.quarter_turns = static_cast<int>(a >> 62);
  const double u01 = static_cast<double>(b >> 11) * 0x1.0p-53;  // [0, 1)
  aug.zoom = 0.5 + 0.5 * u01;
  return aug;
}

GraspRectangle to_network_pixels(const GraspRectangle& rect, const CropWindow& window) {
  // output_col(u) = (u - col0 + 0.5) / scale - 0.5, likewise for rows.
  const double s = 1.0 / window.scale();
  Eigen::Matrix<double, 2, 3> a;
  a << s, 0, (0.5 - window.col0) * s - 0.5, 0, s, (0.5 - window.row0) * s - 0.5;
  return rect.transformed(a);
}

namespace {

// One quarter turn counter-clockwise as seen in the image about the centre of a
// size x size image: (u, v) -> (v, size - 1 - u).
std::vector<float> rotate_quarter(const std::vector<float>& in, int size) {
  std::vector<float> out(in.size());
  const auto n = static_cast<std::size_t>(size);
  for (std::size_t r = 0; r < n; ++r) {
    for (std::size_t c = 0; c < n; ++c) out[r * n + c] = in[c * n + (n - 1 - r)];
  }
  return out;
}

}  // namespace

NetworkView make_network_view(const GraspSample& sample, const Augmentation& aug) {
  NetworkView view;
  const CropWindow& base = sample.window;
  view.size = base.output_size;
  view.window = base;
  if (aug.zoom != 1.0) {
    const int side = std::max(1, static_cast<int>(std::lround(base.size * aug.zoom)));
    const double centre_v = base.row0 + (base.size - 1) / 2.0;
    const double centre_u = base.col0 + (base.size - 1) / 2.0;
    view.window = crop_around(sample.depth_m, centre_v, centre_u, side, base.output_size);
  }
  view.input = prepare_depth(sample.depth_m, view.window).network_in;
  for (const GraspRectangle& r : sample.positives) {
    view.positives.push_back(to_network_pixels(r, view.window));
  }
  for (const GraspRectangle& r : sample.negatives) {
    view.negatives.push_back(to_network_pixels(r, view.window));
  }
  const int turns = ((aug.quarter_turns % 4) + 4) % 4;
  Eigen::Matrix<double, 2, 3> quarter;
  quarter << 0, 1, 0, -1, 0, view.size - 1;
  for (int t = 0; t < turns; ++t) {
    view.input = rotate_quarter(view.input, view.size);
    for (GraspRectangle& r : view.positives) r = r.transformed(quarter);
    for (GraspRectangle& r : view.negatives) r = r.transformed(quarter);
  }
  return view;
}

}  // namespace ggtwin::dataset
