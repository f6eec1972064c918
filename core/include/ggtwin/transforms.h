// Rigid transforms (Eigen::Isometry3d, named T_<to>_<from>) built from the forms
// scenario files and URDFs use.
#pragma once

#include <Eigen/Geometry>

namespace ggtwin {

// URDF convention: rotation R = Rz(yaw) * Ry(pitch) * Rx(roll) about fixed axes, then
// translation xyz (metres).
Eigen::Isometry3d pose_from_xyz_rpy(const Eigen::Vector3d& xyz_m, const Eigen::Vector3d& rpy_rad);

}  // namespace ggtwin
