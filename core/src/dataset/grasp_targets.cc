#include "ggtwin/dataset/grasp_targets.h"

#include <algorithm>
#include <cmath>

namespace ggtwin::dataset {

bool rectangle_contains(const GraspRectangle& rect, double u_px, double v_px) {
  const double du = u_px - rect.u_px, dv = v_px - rect.v_px;
  const double along = du * std::cos(rect.angle_rad) - dv * std::sin(rect.angle_rad);
  const double across = du * std::sin(rect.angle_rad) + dv * std::cos(rect.angle_rad);
  constexpr double kEdgeTolerancePx = 1e-9;  // edges through pixel centres count as inside
  return std::abs(along) <= rect.opening_px / 2.0 + kEdgeTolerancePx &&
         std::abs(across) <= rect.jaw_px / 2.0 + kEdgeTolerancePx;
}

GraspTargets make_grasp_targets(const std::vector<GraspRectangle>& positives, int size) {
  GraspTargets t;
  t.size = size;
  const std::size_t n = static_cast<std::size_t>(size) * static_cast<std::size_t>(size);
  t.q.assign(n, 0.0f);
  t.cos2phi.assign(n, 1.0f);
  t.sin2phi.assign(n, 0.0f);
  t.width.assign(n, 0.0f);
  for (const GraspRectangle& full : positives) {
    GraspRectangle third = full;
    third.opening_px = full.opening_px / 3.0;
    const auto cos2 = static_cast<float>(std::cos(2.0 * full.angle_rad));
    const auto sin2 = static_cast<float>(std::sin(2.0 * full.angle_rad));
    const auto width = static_cast<float>(std::min(full.opening_px, kWidthScalePx) / kWidthScalePx);
    // Bounding box of the corners, clipped to the image.
    double u0 = 1e300, u1 = -1e300, v0 = 1e300, v1 = -1e300;
    for (const Eigen::Vector2d& c : third.corners()) {
      u0 = std::min(u0, c.x());
      u1 = std::max(u1, c.x());
      v0 = std::min(v0, c.y());
      v1 = std::max(v1, c.y());
    }
    const int c0 = std::max(0, static_cast<int>(std::floor(u0)));
    const int c1 = std::min(size - 1, static_cast<int>(std::ceil(u1)));
    const int r0 = std::max(0, static_cast<int>(std::floor(v0)));
    const int r1 = std::min(size - 1, static_cast<int>(std::ceil(v1)));
    for (int r = r0; r <= r1; ++r) {
      for (int c = c0; c <= c1; ++c) {
        if (!rectangle_contains(third, c, r)) continue;
        const std::size_t i = static_cast<std::size_t>(r) * static_cast<std::size_t>(size) +
                              static_cast<std::size_t>(c);
        t.q[i] = 1.0f;
        t.cos2phi[i] = cos2;
        t.sin2phi[i] = sin2;
        t.width[i] = width;
      }
    }
  }
  return t;
}

}  // namespace ggtwin::dataset
