// Kinematic error (paper Sec. VI-D) as hooks on the control loop, so that the loop
// that also drives the real robot carries no experiment of its own. The arm receives
// v_c = v * (I + C) for the linear velocity (v a row vector) of velocity-controlled
// commands, C drawn once per attempt (sample_kinematic_error); a `pose_move` command
// is the arm's own position control and goes undistorted (the paper's open loop is
// under error only for its descent from the pre-grasp pose).
#pragma once

#include <Eigen/Core>

#include "ggtwin/control_loop.h"

namespace ggtwin::sim {

// What the controller is told of the tool's pose under the error.
//  - `measured` (the paper's experiment): only the command is distorted; the tool pose
//    the controller sees and the frames' camera pose are the arm's measured ones (the
//    paper's controllers read the driver's tool pose), so a controller that servos on
//    its tool pose towards a fixed target still converges.
//  - `commanded`: a robot whose own kinematic model is wrong; its idea of where its
//    tool and camera are follows the commanded v, so the controller's tool pose and
//    the frames' camera pose carry the accumulated difference and only what the
//    camera sees relative to itself corrects it.
enum class PoseFeedback { measured, commanded };

// Adds the error's hooks to `loop` (after any added before): I_plus_C = I + C.
void add_kinematic_error(ControlLoop& loop, const Eigen::Matrix3d& I_plus_C,
                         PoseFeedback feedback = PoseFeedback::measured);

}  // namespace ggtwin::sim
