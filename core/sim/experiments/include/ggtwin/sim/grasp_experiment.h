// The random parts of the paper's experiments, each drawn from its own seed: the
// object movement of the dynamic protocols (Sec. VI-B: at least 100 mm and 25 deg,
// once, after the attempt has begun) and the kinematic error of Sec. VI-D
// (v_c = v (I + C), every c ~ N(0, sigma^2), drawn at the start of an attempt).
#pragma once

#include <Eigen/Geometry>
#include <cstdint>

#include "ggtwin/sim/physics_world.h"

namespace ggtwin::sim {

struct MovementOptions {
  double min_translation_m = 0.10;
  double max_translation_m = 0.16;
  double min_rotation_deg = 25.0;
  double max_rotation_deg = 60.0;
  double earliest_s = 0.4;  // after the attempt began
  double latest_s = 1.2;
  double margin_m = 0.03;  // the moved centre stays this far inside the workspace
};

// A planar rigid motion of the objects about their centroid: rotation about the
// vertical through `centroid_xy_m`, then translation.
struct PlannedMovement {
  double at_s = 0.0;  // attempt time at which it happens
  Eigen::Vector2d centroid_xy_m = Eigen::Vector2d::Zero();
  Eigen::Vector2d translation_xy_m = Eigen::Vector2d::Zero();
  double rotation_rad = 0.0;  // signed, |.| within [min, max]_rotation_deg
};

// Draws a movement whose translation and rotation meet the minimums and whose moved
// centroid lies inside `workspace` (less the margin); deterministic from `seed`.
// Throws InputError when the options cannot be met (e.g. min > max).
PlannedMovement plan_movement(const MovementOptions& options, const Workspace& workspace,
                              const Eigen::Vector2d& centroid_xy_m, std::uint64_t seed);

// Where the movement takes a pose lying on the table.
Eigen::Isometry3d moved_pose(const PlannedMovement& movement,
                             const Eigen::Isometry3d& T_base_object);

// I + C for the linear velocity, every entry of C ~ N(0, sigma^2); identity for 0.
Eigen::Matrix3d sample_kinematic_error(double sigma, std::uint64_t seed);

}  // namespace ggtwin::sim
