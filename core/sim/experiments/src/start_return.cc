#include "start_return.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace ggtwin::sim {

StartReturnStep start_return_step(const Eigen::Isometry3d& T, const Eigen::Isometry3d& T_start,
                                  double gain_per_s, double max_linear_mps, double max_yaw_radps) {
  StartReturnStep s;
  const Eigen::Vector3d e = T_start.translation() - T.translation();
  const double start_yaw = std::atan2(T_start.linear()(1, 0), T_start.linear()(0, 0));
  const double yaw = std::atan2(T.linear()(1, 0), T.linear()(0, 0));
  const double e_yaw = std::remainder(start_yaw - yaw, 2.0 * std::numbers::pi);
  s.distance_m = e.norm();
  s.arrived = s.distance_m < 0.003 && std::abs(e_yaw) < 0.02;
  s.twist.linear_mps = gain_per_s * e;
  if (max_linear_mps > 0.0 && s.twist.linear_mps.norm() > max_linear_mps)
    s.twist.linear_mps *= max_linear_mps / s.twist.linear_mps.norm();
  s.twist.angular_radps.z() = std::clamp(gain_per_s * e_yaw, -max_yaw_radps, max_yaw_radps);
  return s;
}

}  // namespace ggtwin::sim
