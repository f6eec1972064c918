// Figures of a depth sensor's imperfections measured from its frames alone, the same way
// for real and simulated frames, so the twin's sensor model can be set against real data
// (`ggtwin datagen --sensor-stats`):
//  - hole fraction: invalid pixels over all pixels;
//  - hole patches: the sizes of 8-connected regions of invalid pixels;
//  - noise against depth: from the second difference r = z(p) - (z(p-1) + z(p+1)) / 2 along
//    rows and columns, which a locally planar surface makes zero; for independent noise of
//    std sigma its variance is 1.5 sigma^2. Differences over 5 mm are edges, not noise,
//    and are left out; quantisation shows in it as it does in the sensor;
//  - the depth step: the most common difference between neighbouring unequal depths
//    below 5 mm (the quantisation unit where the sensor quantises);
//  - flying pixels: valid pixels between two horizontal neighbours that differ from each
//    other by more than 20 mm, at least 5 mm from both (a mix of both surfaces).
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "ggtwin/depth_image.h"

namespace ggtwin {

struct DepthStatistics {
  std::size_t frames = 0;
  std::size_t pixels = 0, invalid = 0, valid = 0;
  std::vector<std::uint32_t> hole_patch_px;  // every hole patch's size
  std::size_t flying = 0;
  double bin_width_m = 0.1;
  // Per depth bin (index floor(z / bin_width_m)): count and sum of squared second
  // differences.
  std::map<int, std::pair<std::size_t, double>> second_difference;
  std::map<std::int64_t, std::size_t> steps_um;  // neighbour depth steps, micrometres
  std::vector<float> depth_sample_m;             // every 97th valid depth (range figures)

  void add(const DepthImage& depth);
  void merge(const DepthStatistics& other);

  [[nodiscard]] double hole_fraction() const;
  // The q-quantile of hole patch sizes (px), 0 without holes.
  [[nodiscard]] double hole_patch_quantile_px(double q) const;
  // Share of the invalid pixels that lie in patches of at least `min_px` pixels.
  [[nodiscard]] double hole_share_in_patches_of(std::size_t min_px) const;
  [[nodiscard]] double flying_fraction() const;
  // Noise std (m) in depth bin `bin`, NaN with fewer than 100 samples.
  [[nodiscard]] double noise_sigma_m(int bin) const;
  // The most common depth step (m), NaN when none was seen.
  [[nodiscard]] double depth_step_m() const;
  // The q-quantile of the valid depths (m), NaN without any.
  [[nodiscard]] double depth_quantile_m(double q) const;
};

}  // namespace ggtwin
