#include "ggtwin/grasp_alignment.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace ggtwin {

std::optional<double> table_height_m(const SurfaceLookup& surface, int grid_px, int stride_px) {
  std::vector<double> z;
  const int stride = std::max(stride_px, 1);
  for (int row = 0; row < grid_px; row += stride)
    for (int col = 0; col < grid_px; col += stride)
      if (const std::optional<Eigen::Vector3d> p = surface(col, row)) z.push_back(p->z());
  if (z.empty()) return std::nullopt;
  const auto mid = z.begin() + static_cast<std::ptrdiff_t>(z.size() / 2);
  std::nth_element(z.begin(), mid, z.end());
  return *mid;
}

double narrowest_closing_angle(double image_angle_rad,
                               const std::function<double(double)>& extent_at,
                               const AlignmentOptions& o) {
  const double own = extent_at(image_angle_rad);
  double best_angle = image_angle_rad, best = own;
  const int steps =
      o.step_rad > 0.0 ? static_cast<int>(std::floor(o.search_rad / o.step_rad + 1e-9)) : 0;
  for (int k = -steps; k <= steps; ++k) {
    if (k == 0) continue;
    const double a = image_angle_rad + k * o.step_rad;
    const double e = extent_at(a);
    if (e < best) {
      best = e;
      best_angle = a;
    }
  }
  const bool narrower_enough =
      best < own - o.min_gain_m && best < (1.0 - o.min_gain_fraction) * own;
  return narrower_enough ? wrap_grasp_angle(best_angle) : image_angle_rad;
}

ShiftedGrasp shift_grasp_off_tip(const ImageGrasp& image, const WorldGrasp& world,
                                 const SurfaceLookup& surface, double px_per_m, double floor_z_m,
                                 const TipShiftOptions& o) {
  ShiftedGrasp out{image, world, 0.0};
  const int u0 = static_cast<int>(std::lround(image.u_px));
  const int v0 = static_cast<int>(std::lround(image.v_px));
  const std::optional<Eigen::Vector3d> centre = surface(u0, v0);
  if (!centre || !(px_per_m > 0.0) || !(centre->z() > floor_z_m)) return out;
  // The pads' line in the image (across the closing line) and in the base frame.
  const Eigen::Vector2d along_pads(std::sin(image.angle_rad), std::cos(image.angle_rad));
  const Eigen::Vector3d pads_axis(-std::sin(world.angle_rad), std::cos(world.angle_rad), 0.0);
  std::vector<WalkSample> line;
  double t_minus = 0.0, t_plus = 0.0;
  const Eigen::Vector2d start(u0, v0);
  for (double sign : {-1.0, 1.0}) {
    walk_surface(surface, start, sign * along_pads, 1.0, o.reach_m * px_per_m, floor_z_m, *centre,
                 pads_axis, [&](const WalkSample& w) {
                   t_minus = std::min(t_minus, w.t);
                   t_plus = std::max(t_plus, w.t);
                   line.push_back(w);
                 });
  }
  const double need = 0.5 * o.jaw_m + o.margin_m;
  double shift = 0.0;
  if (t_plus - t_minus < 2.0 * need) {  // shorter than the pads and margins: centre them on it
    shift = std::clamp(0.5 * (t_plus + t_minus), -o.max_shift_m, o.max_shift_m);
  } else if (t_plus < need) {
    shift = std::max({t_plus - need, -o.max_shift_m, t_minus + need});
  } else if (-t_minus < need) {
    shift = std::min({need + t_minus, o.max_shift_m, t_plus - need});
  }
  if (shift == 0.0 || line.empty()) return out;
  const WalkSample& nearest = nearest_sample(line, shift);
  out.image.u_px = nearest.u;
  out.image.v_px = nearest.v;
  const Eigen::Vector3d moved = *centre + shift * pads_axis;
  out.world.position_m = Eigen::Vector3d(moved.x(), moved.y(), nearest.p.z());
  out.shift_m = shift;
  return out;
}

}  // namespace ggtwin
