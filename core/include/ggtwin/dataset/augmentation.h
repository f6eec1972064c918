// Training views: the network input of a sample and its rectangles in network pixels,
// optionally augmented by a quarter-turn rotation and a zoom in U(0.5, 1.0) (the
// reference's choices), applied identically to depth and rectangles. The zoom shrinks
// the sample's crop window about its centre and the crop is resized to the network size
// by prepare_depth, the detector's own preprocessing; the rotation then turns the
// prepared image and the rectangles exactly (no resampling).
#pragma once

#include <cstdint>
#include <vector>

#include "ggtwin/dataset/grasp_dataset.h"

namespace ggtwin::dataset {

struct Augmentation {
  int quarter_turns = 0;  // counter-clockwise as seen in the image, 0..3
  double zoom = 1.0;      // crop side = zoom * window side
};

// Deterministic from (seed, epoch, sample index) alone: no hidden RNG state, so a
// resumed training draws exactly what an uninterrupted one would.
Augmentation random_augmentation(std::uint64_t seed, std::uint64_t epoch, std::uint64_t index);

struct NetworkView {
  int size = 0;
  std::vector<float> input;                          // size^2, prepare_depth's network_in
  std::vector<GraspRectangle> positives, negatives;  // network pixels
  CropWindow window;                                 // the crop actually used (before rotation)
};

// Throws InputError when the crop holds no valid depth.
NetworkView make_network_view(const GraspSample& sample, const Augmentation& augmentation = {});

// Rectangles in image pixels -> network pixels of `window` (no rotation).
GraspRectangle to_network_pixels(const GraspRectangle& rect, const CropWindow& window);

// splitmix64: the mixing function behind random_augmentation and training shuffles.
std::uint64_t mix_bits(std::uint64_t x);

}  // namespace ggtwin::dataset
