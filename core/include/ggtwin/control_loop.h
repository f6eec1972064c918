// One control cycle, the same in simulation and on hardware: advance time (a world
// step, or wait for the next tick of the wall clock), move the camera with the arm,
// grab, detect on a new frame, ask the controller, send its command.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <utility>

#include "ggtwin/controller.h"
#include "ggtwin/rig.h"
#include "ggtwin/safety_limits.h"

namespace ggtwin {

struct CycleReport {
  double time_s = 0.0;
  bool new_frame = false;
  std::optional<DepthFrame> frame;
  std::optional<Detection> detection;
  std::string detection_error;  // why a new frame gave no detection, if it did not
  ControlCommand command;
};

class ControlLoop {
 public:
  ControlLoop(Rig& rig, double control_rate_hz);
  CycleReport cycle();
  [[nodiscard]] double period_s() const { return period_s_; }
  // Kinematic error (paper Sec. VI-D): the arm receives v_c = v * (I + C) for the
  // linear velocity (v a row vector) of velocity-controlled commands, C drawn once per
  // attempt; a `pose_move` command is the arm's own position control and goes
  // undistorted (the paper's open loop is under error only for its descent from the
  // pre-grasp pose). Identity: none.
  //  - `measured` (the paper's experiment): only the command is distorted; the tool pose
  //    the controller sees and the frames' camera pose are the arm's measured ones (the
  //    paper's controllers read the driver's tool pose), so a controller that servos on
  //    its tool pose towards a fixed target still converges.
  //  - `commanded`: a robot whose own kinematic model is wrong; its idea of where its
  //    tool and camera are follows the commanded v, so the controller's tool pose and
  //    the frames' camera pose carry the accumulated difference and only what the
  //    camera sees relative to itself corrects it.
  enum class PoseFeedback { measured, commanded };
  void set_linear_velocity_error(const Eigen::Matrix3d& I_plus_C,
                                 PoseFeedback feedback = PoseFeedback::measured) {
    I_plus_C_ = I_plus_C;
    feedback_ = feedback;
    believed_minus_real_m_.setZero();
  }
  // Hooks for experiments that change one factor of an attempt: `detection` sees each
  // detection before the controller does, `command` each command before the kinematic
  // error and the safety limits. Empty (the default): none.
  void set_detection_hook(std::function<void(Detection&)> hook) {
    detection_hook_ = std::move(hook);
  }
  void set_command_hook(std::function<void(ControlCommand&)> hook) {
    command_hook_ = std::move(hook);
  }
  // The scenario's safety limits, applied to every twist before it reaches the arm.
  [[nodiscard]] SafetyLimits& safety() { return safety_; }

 private:
  void advance_time();
  Rig& rig_;
  double period_s_;
  double next_tick_s_ = 0.0;
  SafetyLimits safety_;
  bool wants_frames_ = true;  // the controller's last word on frames
  Eigen::Matrix3d I_plus_C_ = Eigen::Matrix3d::Identity();
  PoseFeedback feedback_ = PoseFeedback::measured;
  Eigen::Vector3d believed_minus_real_m_ = Eigen::Vector3d::Zero();  // `commanded` only
  std::function<void(Detection&)> detection_hook_;
  std::function<void(ControlCommand&)> command_hook_;
};

}  // namespace ggtwin
