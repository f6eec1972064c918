// What the grasping controllers share: the tool's yaw error to a grasp, the goal
// position under a detected surface point, and clipped proportional velocities.
#pragma once

#include <Eigen/Geometry>

#include "ggtwin/controller.h"
#include "ggtwin/grasp.h"
#include "ggtwin/twist.h"

namespace ggtwin {

// Yaw of the grasp minus the yaw of the tool's closing axis (x), wrapped by pi
// (a parallel-jaw grasp is symmetric under a half turn).
double grasp_yaw_error(const Eigen::Isometry3d& T_base_tool, double grasp_angle_rad);

// Where the tool frame (between the fingertips) must be to close on the surface point
// `surface_m`: `depth_m` below it, never lower than `min_tool_z_m`.
Eigen::Vector3d grasp_goal_position(const Eigen::Vector3d& surface_m, double depth_m,
                                    double min_tool_z_m);

// Whether contact ends a descent: the end effector is pushed up (base +z) by at least
// `stop_force_n` where the arm measures force (the reference controllers stop at 2 N
// open loop, 5 N closed loop, on the Mico's tool wrench), else a finger touches.
bool contact_stops_descent(const Observation& obs, double stop_force_n);

// Per-axis clip of a linear velocity (|v_i| <= limit_i).
Eigen::Vector3d clip_per_axis(const Eigen::Vector3d& v, const Eigen::Vector3d& limit);

}  // namespace ggtwin
