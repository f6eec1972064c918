#include "ggtwin/grasp_centring.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace ggtwin {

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

  double t_minus = 0.0, t_plus = 0.0;  // outermost object points along the axis, m
  struct Sample {
    int u, v;
    Eigen::Vector3d p;
    double t;  // along the axis from the centre, m
  };
  std::vector<Sample> centre_line;  // object pixels of the centre line
  auto walk = [&](double off_px, double sign) {
    for (double s = 0.0; s <= max_px; s += 1.0) {
      const int iu = static_cast<int>(std::lround(u0 + off_px * across.x() + sign * s * dir.x()));
      const int iv = static_cast<int>(std::lround(v0 + off_px * across.y() + sign * s * dir.y()));
      const std::optional<Eigen::Vector3d> p = surface(iu, iv);
      if (!p || !(p->z() > floor_z)) return;
      const double t = (*p - *centre).dot(axis);
      t_minus = std::min(t_minus, t);
      t_plus = std::max(t_plus, t);
      if (off_px == 0.0) centre_line.push_back({iu, iv, *p, t});
    }
  };
  for (double off : {0.0, -half_jaw_px, half_jaw_px})
    for (double sign : {-1.0, 1.0}) walk(off, sign);
  out.extent_m = t_plus - t_minus;
  if (out.extent_m > o.max_extent_m || centre_line.empty()) return out;
  const double shift = std::clamp(0.5 * (t_plus + t_minus), -o.max_shift_m, o.max_shift_m);
  // The image pixel: the centre line's nearest the new centre.
  const Sample& nearest = *std::min_element(centre_line.begin(), centre_line.end(),
                                            [shift](const Sample& a, const Sample& b) {
                                              return std::abs(a.t - shift) < std::abs(b.t - shift);
                                            });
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
