#include "ggtwin/grasp_clearance.h"

#include <algorithm>
#include <cmath>

namespace ggtwin {

FingerClearance finger_clearance(const ImageGrasp& image, const WorldGrasp& world,
                                 const SurfaceLookup& surface, double px_per_m, double floor_z_m,
                                 const FingerClearanceOptions& o) {
  FingerClearance out;
  // A grasp pixel without depth (px_per_m infinite) tells nothing about the fingers.
  if (!(px_per_m > 0.0 && std::isfinite(px_per_m))) return out;
  const Eigen::Vector3d& c = world.position_m;
  const double tip_z =
      grasp_goal_position(c, o.grasp_depth_m, o.min_tool_z_m).z() - o.pad_below_tool_m;
  const double opening = std::clamp(world.width_m + o.width_margin_m, 0.0, o.max_opening_m);
  // The footprint of one finger, in the base frame, along the closing axis from the
  // centre and across it; grown by the slack outward and sideways, not inward, where
  // the object being grasped is.
  const double t_in = 0.5 * opening;
  const double t_out = 0.5 * opening + o.finger_thickness_m + o.slack_m;
  const double half_across = 0.5 * o.jaw_m + o.slack_m;
  const Eigen::Vector3d axis(std::cos(world.angle_rad), std::sin(world.angle_rad), 0.0);
  const Eigen::Vector3d across(-axis.y(), axis.x(), 0.0);
  // The grid window around it: surface above the grasp's is nearer the camera and spans
  // more pixels per metre, surface below fewer; a quarter less and 30 % more than at the
  // grasp's depth cover the heights and the wrist camera's tilt met here.
  const Eigen::Vector2d dir(std::cos(image.angle_rad), -std::sin(image.angle_rad));  // (u, v)
  const Eigen::Vector2d side(-dir.y(), dir.x());
  const double s_lo = 0.75 * t_in * px_per_m, s_hi = 1.3 * t_out * px_per_m;
  const double a_hi = 1.3 * half_across * px_per_m;
  // Samples about 2 mm apart: a finger is 12 mm thick.
  const double step = std::max(1.0, 0.002 * px_per_m);
  for (const double sign : {-1.0, 1.0}) {
    for (double s = std::max(0.0, s_lo); s <= s_hi; s += step) {
      for (double a = -a_hi; a <= a_hi; a += step) {
        const Eigen::Vector2d px =
            Eigen::Vector2d(image.u_px, image.v_px) + sign * s * dir + a * side;
        const std::optional<Eigen::Vector3d> p =
            surface(static_cast<int>(std::lround(px.x())), static_cast<int>(std::lround(px.y())));
        if (!p || !(p->z() > floor_z_m)) continue;
        const Eigen::Vector3d d = *p - c;
        // The image direction may be the world axis's either way round (a half turn is
        // the same grasp): the side is the one the pixel walk went to.
        const double t = std::abs(d.dot(axis));
        if (t < t_in || t > t_out || std::abs(d.dot(across)) > half_across) continue;
        out.excess_m = std::max(out.excess_m, p->z() - tip_z);
      }
    }
  }
  // Fingers stopped on something still close on the object where enough of it stands
  // between the pads above their tips.
  out.grip_m = c.z() - (tip_z + std::max(0.0, out.excess_m));
  out.collides = out.excess_m > o.slack_m && !(out.grip_m >= o.min_grip_m);
  return out;
}

}  // namespace ggtwin
