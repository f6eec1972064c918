#include "ggtwin/grasp_on_mask.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace ggtwin {
namespace {

struct Pixel {
  int row = -1, col = -1;
};

// The set pixel nearest (u, v) within `radius_px`, or row -1.
Pixel nearest_mask_pixel(const dataset::BinaryMask& mask, double u_px, double v_px,
                         double radius_px) {
  Pixel best;
  double best_d2 = radius_px * radius_px;
  const int r0 = static_cast<int>(std::floor(v_px - radius_px)),
            r1 = static_cast<int>(std::ceil(v_px + radius_px));
  const int c0 = static_cast<int>(std::floor(u_px - radius_px)),
            c1 = static_cast<int>(std::ceil(u_px + radius_px));
  for (int r = std::max(r0, 0); r <= std::min(r1, mask.height - 1); ++r) {
    for (int c = std::max(c0, 0); c <= std::min(c1, mask.width - 1); ++c) {
      if (!mask.at(r, c)) continue;
      const double d2 = (c - u_px) * (c - u_px) + (r - v_px) * (r - v_px);
      if (d2 <= best_d2) {
        best_d2 = d2;
        best = {r, c};
      }
    }
  }
  return best;
}

int round_px(double x) { return static_cast<int>(std::lround(x)); }

}  // namespace

double distance_to_mask_px(const dataset::BinaryMask& mask, double u_px, double v_px) {
  if (mask.at(round_px(v_px), round_px(u_px))) return 0.0;
  double best = std::numeric_limits<double>::infinity();
  for (int r = 0; r < mask.height; ++r)
    for (int c = 0; c < mask.width; ++c)
      if (mask.at(r, c)) best = std::min(best, std::hypot(c - u_px, r - v_px));
  return best;
}

double object_extent_across_m(const DepthImage& depth, const CameraIntrinsics& intrinsics,
                              const dataset::BinaryMask& mask, const ImageGrasp& grasp,
                              double tolerance_px) {
  double u0 = grasp.u_px, v0 = grasp.v_px;
  if (!mask.at(round_px(v0), round_px(u0))) {
    const Pixel p = nearest_mask_pixel(mask, u0, v0, tolerance_px);
    if (p.row < 0) return std::numeric_limits<double>::quiet_NaN();
    u0 = p.col;
    v0 = p.row;
  }
  // Walk the closing axis (cos, -sin) in (u, v) both ways in half-pixel steps while on the
  // mask; the run's ends are the last samples on it.
  const double du = std::cos(grasp.angle_rad) * 0.5, dv = -std::sin(grasp.angle_rad) * 0.5;
  std::vector<float> z_m;
  double ends_u[2] = {u0, u0}, ends_v[2] = {v0, v0};
  for (int side = 0; side < 2; ++side) {
    const double s = side == 0 ? 1.0 : -1.0;
    for (int k = side == 0 ? 0 : 1;; ++k) {
      const double u = u0 + s * k * du, v = v0 + s * k * dv;
      const int r = round_px(v), c = round_px(u);
      if (!mask.at(r, c)) break;
      ends_u[side] = u;
      ends_v[side] = v;
      const float d = depth.at(r, c);
      if (DepthImage::valid(d)) z_m.push_back(d);
    }
  }
  if (z_m.empty()) return std::numeric_limits<double>::quiet_NaN();
  const auto mid = z_m.begin() + static_cast<std::ptrdiff_t>(z_m.size() / 2);
  std::nth_element(z_m.begin(), mid, z_m.end());
  const double z = *mid;
  // A run of n samples covers its end pixels whole: half a pixel more at each end.
  const double len_px = std::hypot(ends_u[0] - ends_u[1], ends_v[0] - ends_v[1]) + 1.0;
  const double cu = std::cos(grasp.angle_rad), sv = std::sin(grasp.angle_rad);
  const Eigen::Vector3d a = intrinsics.deproject(0.0, 0.0, z);
  const Eigen::Vector3d b = intrinsics.deproject(len_px * cu, -len_px * sv, z);
  return (b - a).norm();
}

GraspOnMask score_grasp_on_mask(const DepthImage& depth, const CameraIntrinsics& intrinsics,
                                const dataset::BinaryMask& mask, const ImageGrasp& grasp,
                                const GraspOnMaskOptions& options) {
  GraspOnMask out;
  out.distance_px = distance_to_mask_px(mask, grasp.u_px, grasp.v_px);
  out.on_object = out.distance_px <= options.tolerance_px;
  if (!out.on_object) return out;
  out.object_extent_m =
      object_extent_across_m(depth, intrinsics, mask, grasp, options.tolerance_px);
  out.fits = std::isfinite(out.object_extent_m) && out.object_extent_m <= options.opening_m;
  return out;
}

}  // namespace ggtwin
