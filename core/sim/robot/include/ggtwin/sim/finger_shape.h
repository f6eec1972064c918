// A parallel-jaw finger's shape as its robot description gives it: the one collision
// box of the link a prismatic finger joint moves, measured in the frame of the link it
// hangs from (the tool frame: z the approach direction, the joint's axis the closing
// direction).
#pragma once

#include <optional>

#include "ggtwin/gripper_geometry.h"
#include "ggtwin/sim/robot_model.h"

namespace ggtwin::sim {

// `hand` with finger_thickness_m (along the joint axis), finger_width_m (across it),
// finger_length_m (along z) and tip_below_tool_m (the box's furthest reach along +z)
// taken from the box, rounded to the micrometre (below any URDF's precision, so that
// summing its corners leaves no float residue); empty where the joint is not prismatic
// or its link has not exactly one box.
std::optional<GripperGeometry> finger_shape_from_urdf(const RobotModel& model, int finger_joint,
                                                      GripperGeometry hand);

}  // namespace ggtwin::sim
