// Rigid transforms (Eigen::Isometry3d, named T_<to>_<from>) built from the forms
// scenario files and URDFs use.
#pragma once

#include <Eigen/Geometry>

namespace ggtwin {

// URDF convention: rotation R = Rz(yaw) * Ry(pitch) * Rx(roll) about fixed axes, then
// translation xyz (metres).
Eigen::Isometry3d pose_from_xyz_rpy(const Eigen::Vector3d& xyz_m, const Eigen::Vector3d& rpy_rad);

// A camera's optical frame (x right, y down, z forward) at `position`, z along `forward`,
// x along `right_hint` made orthogonal to it (right_hint must not be parallel to forward).
Eigen::Isometry3d optical_frame_looking_along(const Eigen::Vector3d& position,
                                              const Eigen::Vector3d& forward,
                                              const Eigen::Vector3d& right_hint);

}  // namespace ggtwin
