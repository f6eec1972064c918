// A depth image in metres: row-major float32, NaN marks an invalid pixel.
#pragma once

#include <cmath>
#include <cstddef>
#include <vector>

namespace ggtwin {

struct DepthImage {
  int width = 0;
  int height = 0;
  std::vector<float> depth_m;  // height * width values, row-major

  DepthImage() = default;
  DepthImage(int width_px, int height_px, float fill_m = 0.0f)
      : width(width_px),
        height(height_px),
        depth_m(static_cast<std::size_t>(width_px) * static_cast<std::size_t>(height_px), fill_m) {}

  [[nodiscard]] bool empty() const { return width <= 0 || height <= 0 || depth_m.empty(); }
  [[nodiscard]] float at(int row, int col) const { return depth_m[index(row, col)]; }
  float& at(int row, int col) { return depth_m[index(row, col)]; }
  [[nodiscard]] static bool valid(float d_m) { return std::isfinite(d_m) && d_m > 0.0f; }

 private:
  [[nodiscard]] std::size_t index(int row, int col) const {
    return static_cast<std::size_t>(row) * static_cast<std::size_t>(width) +
           static_cast<std::size_t>(col);
  }
};

}  // namespace ggtwin
