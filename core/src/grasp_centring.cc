#include "ggtwin/grasp_centring.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace ggtwin {

const WalkSample& nearest_sample(const std::vector<WalkSample>& samples, double t) {
  return *std::min_element(samples.begin(), samples.end(), [t](const auto& a, const auto& b) {
    return std::abs(a.t - t) < std::abs(b.t - t);
  });
}

CentredGrasp centre_grasp_on_depth(const ImageGrasp& image, const WorldGrasp& world,
                                   const SurfaceLookup& surface, double px_per_m,
                                   const CentringOptions& o) {
  CentredGrasp out{image, world, 0.0, false};
  const int u0 = static_cast<int>(std::lround(image.u_px));
  const int v0 = static_cast<int>(std::lround(image.v_px));
  const std::optional<Eigen::Vector3d> centre = surface(u0, v0);
  if (!centre || !(px_per_m > 0.0)) return out;
  const Eigen::Vector2d dir(std::cos(image.angle_rad), -std::sin(image.angle_rad));  // (u, v)
  const Eigen::Vector2d across(-dir.y(), dir.x());
  const Eigen::Vector3d axis(std::cos(world.angle_rad), std::sin(world.angle_rad), 0.0);
  const double floor_z =
      std::max(centre->z() - o.grasp_depth_m - o.pad_below_tool_m + 0.002, o.min_floor_z_m);
  const double max_px = 1.5 * o.max_extent_m * px_per_m;
  const double half_jaw_px = 0.5 * o.jaw_m * px_per_m;

  double t_minus = 0.0, t_plus = 0.0;   // outermost object points along the axis, m
  std::vector<WalkSample> centre_line;  // object pixels of the centre line
  for (double off : {0.0, -half_jaw_px, half_jaw_px}) {
    const Eigen::Vector2d start(u0 + off * across.x(), v0 + off * across.y());
    for (double sign : {-1.0, 1.0}) {
      walk_surface(surface, start, sign * dir, 0.0, max_px, floor_z, *centre, axis,
                   [&](const WalkSample& w) {
                     t_minus = std::min(t_minus, w.t);
                     t_plus = std::max(t_plus, w.t);
                     if (off == 0.0) centre_line.push_back(w);
                   });
    }
  }
  out.extent_m = t_plus - t_minus;
  if (out.extent_m > o.max_extent_m || centre_line.empty()) return out;
  const double shift = std::clamp(0.5 * (t_plus + t_minus), -o.max_shift_m, o.max_shift_m);
  // The image pixel: the centre line's nearest the new centre.
  const WalkSample& nearest = nearest_sample(centre_line, shift);
  out.image.u_px = nearest.u;
  out.image.v_px = nearest.v;
  // The centre goes exactly `shift` along the axis from where it was, at the height of
  // the surface found there.
  const Eigen::Vector3d moved = *centre + shift * axis;
  out.world.position_m = Eigen::Vector3d(moved.x(), moved.y(), nearest.p.z());
  out.world.width_m = std::max(world.width_m, out.extent_m);
  out.image.width_px = std::max(image.width_px, out.extent_m * px_per_m);
  out.moved = true;
  return out;
}

}  // namespace ggtwin
