#include "ggtwin/transforms.h"

namespace ggtwin {

Eigen::Isometry3d pose_from_xyz_rpy(const Eigen::Vector3d& xyz_m, const Eigen::Vector3d& rpy_rad) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = (Eigen::AngleAxisd(rpy_rad.z(), Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(rpy_rad.y(), Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(rpy_rad.x(), Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  T.translation() = xyz_m;
  return T;
}

Eigen::Isometry3d optical_frame_looking_along(const Eigen::Vector3d& position,
                                              const Eigen::Vector3d& forward,
                                              const Eigen::Vector3d& right_hint) {
  const Eigen::Vector3d z = forward.normalized();
  const Eigen::Vector3d x = (right_hint - right_hint.dot(z) * z).normalized();
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear().col(0) = x;
  T.linear().col(1) = z.cross(x);
  T.linear().col(2) = z;
  T.translation() = position;
  return T;
}

}  // namespace ggtwin
