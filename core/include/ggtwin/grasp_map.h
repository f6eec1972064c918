// G = (Q, Phi, W): pixelwise grasp quality, angle and width over the network's
// input image (size x size, row-major).
#pragma once

#include <cstddef>
#include <vector>

namespace ggtwin {

struct GraspMap {
  int size = 0;
  std::vector<float> quality;    // Q in [0, 1] (network output may leave the range)
  std::vector<float> angle_rad;  // Phi in [-pi/2, pi/2)
  std::vector<float> width_px;   // W, opening in network-input pixels

  GraspMap() = default;
  explicit GraspMap(int size_px)
      : size(size_px),
        quality(static_cast<std::size_t>(size_px) * static_cast<std::size_t>(size_px), 0.0f),
        angle_rad(quality.size(), 0.0f),
        width_px(quality.size(), 0.0f) {}

  [[nodiscard]] std::size_t index(int row, int col) const {
    return static_cast<std::size_t>(row) * static_cast<std::size_t>(size) +
           static_cast<std::size_t>(col);
  }
};

}  // namespace ggtwin
