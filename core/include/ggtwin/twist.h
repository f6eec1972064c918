// A 6-D velocity of a frame, expressed in the robot base frame.
#pragma once

#include <Eigen/Core>

namespace ggtwin {

struct Twist {
  Eigen::Vector3d linear_mps = Eigen::Vector3d::Zero();
  Eigen::Vector3d angular_radps = Eigen::Vector3d::Zero();

  static Twist zero() { return {}; }
  [[nodiscard]] bool is_zero() const { return linear_mps.isZero() && angular_radps.isZero(); }
};

// `v` scaled down to norm `limit` where it is longer (direction kept): the speed
// limit every arm applies.
inline Eigen::Vector3d clip_norm(const Eigen::Vector3d& v, double limit) {
  const double n = v.norm();
  return n > limit ? Eigen::Vector3d(v * (limit / n)) : v;
}

}  // namespace ggtwin
