#include "ggtwin/sim/finger_shape.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ggtwin::sim {

namespace {
double to_micrometre(double m) { return std::round(m * 1e6) / 1e6; }
}  // namespace

std::optional<GripperGeometry> finger_shape_from_urdf(const RobotModel& model, int finger_joint,
                                                      GripperGeometry hand) {
  const RobotJoint& joint = model.joints().at(static_cast<std::size_t>(finger_joint));
  if (joint.type != RobotJoint::Type::prismatic) return std::nullopt;
  const RobotLink& link = model.links().at(static_cast<std::size_t>(joint.child_link));
  if (link.collisions.size() != 1 || link.collisions[0].kind != RobotShape::Kind::box)
    return std::nullopt;
  const RobotShape& box = link.collisions[0];
  const Eigen::Isometry3d T_parent_box = joint.T_parent_joint * box.T_link_shape;
  const Eigen::Vector3d closing = (joint.T_parent_joint.linear() * joint.axis).normalized();
  const Eigen::Vector3d approach = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d across = approach.cross(closing).normalized();
  // The box's extent along each axis of the parent frame, from its eight corners.
  double lo[3], hi[3];
  std::fill(lo, lo + 3, std::numeric_limits<double>::infinity());
  std::fill(hi, hi + 3, -std::numeric_limits<double>::infinity());
  for (int c = 0; c < 8; ++c) {
    const Eigen::Vector3d corner_link(((c & 1) ? 0.5 : -0.5) * box.size_m.x(),
                                      ((c & 2) ? 0.5 : -0.5) * box.size_m.y(),
                                      ((c & 4) ? 0.5 : -0.5) * box.size_m.z());
    const Eigen::Vector3d p = T_parent_box * corner_link;
    const double along[3] = {p.dot(closing), p.dot(across), p.dot(approach)};
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], along[a]);
      hi[a] = std::max(hi[a], along[a]);
    }
  }
  hand.finger_thickness_m = to_micrometre(hi[0] - lo[0]);
  hand.finger_width_m = to_micrometre(hi[1] - lo[1]);
  hand.finger_length_m = to_micrometre(hi[2] - lo[2]);
  hand.tip_below_tool_m = to_micrometre(hi[2]);
  return hand;
}

}  // namespace ggtwin::sim
