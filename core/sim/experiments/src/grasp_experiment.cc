#include "ggtwin/sim/grasp_experiment.h"

#include <cmath>
#include <numbers>
#include <random>

#include "ggtwin/error.h"

namespace ggtwin::sim {
namespace {

// Uniform in [0, 1) from the generator's bits only (the standard distributions'
// algorithms differ between library versions; these do not).
double uniform01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

double uniform(std::mt19937_64& rng, double lo, double hi) {
  return lo + (hi - lo) * uniform01(rng);
}

double normal(std::mt19937_64& rng) {  // Box-Muller
  const double u1 = 1.0 - uniform01(rng);
  const double u2 = uniform01(rng);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

}  // namespace

PlannedMovement plan_movement(const MovementOptions& o, const Workspace& workspace,
                              const Eigen::Vector2d& centroid_xy_m, std::uint64_t seed) {
  if (!(o.min_translation_m >= 0.0 && o.min_translation_m <= o.max_translation_m))
    throw InputError("movement: need 0 <= min_translation_m <= max_translation_m");
  if (!(o.min_rotation_deg >= 0.0 && o.min_rotation_deg <= o.max_rotation_deg))
    throw InputError("movement: need 0 <= min_rotation_deg <= max_rotation_deg");
  if (!(o.earliest_s >= 0.0 && o.earliest_s <= o.latest_s))
    throw InputError("movement: need 0 <= earliest_s <= latest_s");
  std::mt19937_64 rng(seed);
  PlannedMovement m;
  m.centroid_xy_m = centroid_xy_m;
  m.at_s = uniform(rng, o.earliest_s, o.latest_s);
  const double deg = uniform(rng, o.min_rotation_deg, o.max_rotation_deg);
  m.rotation_rad = (uniform01(rng) < 0.5 ? -1.0 : 1.0) * deg * std::numbers::pi / 180.0;
  // Rejection sampling of a direction and distance keeping the centre inside; the
  // direction toward the workspace centre is the fallback, always far enough there.
  for (int attempt = 0; attempt < 256; ++attempt) {
    const double angle = uniform(rng, -std::numbers::pi, std::numbers::pi);
    const double dist = uniform(rng, o.min_translation_m, o.max_translation_m);
    const Eigen::Vector2d t = dist * Eigen::Vector2d(std::cos(angle), std::sin(angle));
    if (workspace.contains(centroid_xy_m + t, -o.margin_m)) {
      m.translation_xy_m = t;
      return m;
    }
  }
  Eigen::Vector2d to_centre = workspace.center_xy_m - centroid_xy_m;
  if (to_centre.norm() < 1e-9) to_centre = Eigen::Vector2d(1.0, 0.0);
  m.translation_xy_m = to_centre.normalized() * std::max(o.min_translation_m, to_centre.norm());
  return m;
}

Eigen::Isometry3d moved_pose(const PlannedMovement& m, const Eigen::Isometry3d& T) {
  const Eigen::AngleAxisd R(m.rotation_rad, Eigen::Vector3d::UnitZ());
  Eigen::Vector3d p = T.translation();
  const Eigen::Vector2d rel = p.head<2>() - m.centroid_xy_m;
  p.head<2>() = m.centroid_xy_m + Eigen::Rotation2Dd(m.rotation_rad) * rel + m.translation_xy_m;
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = R.toRotationMatrix() * T.linear();
  out.translation() = p;
  return out;
}

Eigen::Matrix3d sample_kinematic_error(double sigma, std::uint64_t seed) {
  if (!(sigma >= 0.0) || !std::isfinite(sigma)) throw InputError("sigma must be >= 0");
  Eigen::Matrix3d M = Eigen::Matrix3d::Identity();
  if (sigma == 0.0) return M;
  std::mt19937_64 rng(seed);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) M(r, c) += sigma * normal(rng);
  return M;
}

}  // namespace ggtwin::sim
