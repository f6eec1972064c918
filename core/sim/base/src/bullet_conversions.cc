#include "ggtwin/sim/bullet_conversions.h"

namespace ggtwin::sim {

Eigen::Isometry3d to_eigen(const btTransform& T) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  const btMatrix3x3& R = T.getBasis();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out.linear()(r, c) = static_cast<double>(R[r][c]);
  out.translation() = Eigen::Vector3d(T.getOrigin().x(), T.getOrigin().y(), T.getOrigin().z());
  return out;
}

btTransform to_bt(const Eigen::Isometry3d& T) {
  const Eigen::Matrix3d& R = T.linear();
  const Eigen::Vector3d& p = T.translation();
  auto s = [](double v) { return static_cast<btScalar>(v); };
  return btTransform(btMatrix3x3(s(R(0, 0)), s(R(0, 1)), s(R(0, 2)), s(R(1, 0)), s(R(1, 1)),
                                 s(R(1, 2)), s(R(2, 0)), s(R(2, 1)), s(R(2, 2))),
                     btVector3(s(p.x()), s(p.y()), s(p.z())));
}

}  // namespace ggtwin::sim
