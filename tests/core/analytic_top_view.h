// Analytic depth views for the detector's geometric steps: a camera 350 mm straight
// down on a 300 px grid over the table at z = 0, with an 18 mm bar (the household
// marker's size) lying at 30 degrees, optionally a second bar beside it, a ball, or a
// 25 mm cube; grasp helpers in the base frame.
#pragma once

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "ggtwin/grasp.h"
#include "ggtwin/grasp_centring.h"

namespace ggtwin::analytic {

constexpr double kF = 300.0, kC = 149.5, kHeight = 0.35;  // a 300 px grid
constexpr int kGrid = 300;
constexpr double kPxPerM = kF / kHeight;  // at the table; objects are nearer, a little larger

struct Scene {
  enum class Kind { bar, ball, cube } kind = Kind::bar;
  double yaw_rad = M_PI / 6;                 // the bar's axis in the base frame
  Eigen::Vector3d half{0.06, 0.009, 0.009};  // bar; the cube sets its own
  double radius_m = 0.033;
  // A second bar, its centre this far off the first's (base x, y), on the table; as
  // large as the first unless neighbour_half_m says otherwise.
  std::optional<Eigen::Vector2d> neighbour_m;
  std::optional<Eigen::Vector3d> neighbour_half_m;

  // Base frame: x right, y up the image (the camera looks down, image v runs along -y).
  static Eigen::Vector3d ray(double col, double row) {
    return Eigen::Vector3d((col - kC) / kF, -(row - kC) / kF, -1.0).normalized();
  }
  [[nodiscard]] std::optional<Eigen::Vector3d> hit(int col, int row) const {
    if (col < 0 || row < 0 || col >= kGrid || row >= kGrid) return std::nullopt;
    const Eigen::Vector3d o(0, 0, kHeight), d = ray(col, row);
    double t = -o.z() / d.z();  // the table
    if (kind == Kind::ball) {
      const Eigen::Vector3d c(0, 0, radius_m), oc = o - c;
      const double b = oc.dot(d), disc = b * b - (oc.squaredNorm() - radius_m * radius_m);
      if (disc >= 0) t = std::min(t, -b - std::sqrt(disc));
    } else {
      const Eigen::Vector3d h = kind == Kind::cube ? Eigen::Vector3d(0.0125, 0.0125, 0.0125) : half;
      t = std::min(t, box_hit(o, d, Eigen::Vector3d(0, 0, h.z()), h));
      if (neighbour_m && kind == Kind::bar) {
        const Eigen::Vector3d nh = neighbour_half_m.value_or(h);
        t = std::min(
            t, box_hit(o, d, Eigen::Vector3d(neighbour_m->x(), neighbour_m->y(), nh.z()), nh));
      }
    }
    return o + t * d;
  }
  // Slab test of a box yawed by yaw_rad, centred at `centre`: the ray's entry, or +inf.
  [[nodiscard]] double box_hit(const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                               const Eigen::Vector3d& centre, const Eigen::Vector3d& h) const {
    const Eigen::Matrix3d R =
        Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const Eigen::Vector3d ol = R.transpose() * (o - centre);
    const Eigen::Vector3d dl = R.transpose() * d;
    double t0 = 0, t1 = std::numeric_limits<double>::infinity();
    for (int i = 0; i < 3; ++i) {
      const double a = (-h[i] - ol[i]) / dl[i], b = (h[i] - ol[i]) / dl[i];
      t0 = std::max(t0, std::min(a, b));
      t1 = std::min(t1, std::max(a, b));
    }
    return t0 <= t1 ? t0 : std::numeric_limits<double>::infinity();
  }
  [[nodiscard]] SurfaceLookup lookup() const {
    return [this](int c, int r) { return hit(c, r); };
  }
  // The grid pixel looking at the base point (x, y) on the object's top.
  static Eigen::Vector2d pixel_of(const Eigen::Vector3d& p) {
    const double s = kF / (kHeight - p.z());
    return {kC + s * p.x(), kC - s * p.y()};
  }
};

// The camera looks straight down with image v along -y: an image angle a closes along
// the base direction (cos a, sin a) (grasp.h: angle counter-clockwise in the image).
inline WorldGrasp world_of(const Scene& s, const ImageGrasp& g) {
  WorldGrasp w;
  w.position_m =
      *s.hit(static_cast<int>(std::lround(g.u_px)), static_cast<int>(std::lround(g.v_px)));
  w.angle_rad = g.angle_rad;
  w.width_m = 0.05;
  return w;
}

inline ImageGrasp at(const Eigen::Vector3d& p, double angle_rad) {
  const Eigen::Vector2d px = Scene::pixel_of(p).array().round();
  return {.u_px = px.x(), .v_px = px.y(), .angle_rad = angle_rad, .width_px = 50.0};
}

}  // namespace ggtwin::analytic
