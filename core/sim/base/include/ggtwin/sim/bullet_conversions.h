// Rigid transforms between Bullet and Eigen (element by element, no quaternion round
// trip, so a pose converted back and forth is unchanged up to float precision).
#pragma once

#include <LinearMath/btTransform.h>

#include <Eigen/Geometry>

namespace ggtwin::sim {

Eigen::Isometry3d to_eigen(const btTransform& T);
btTransform to_bt(const Eigen::Isometry3d& T);

}  // namespace ggtwin::sim
