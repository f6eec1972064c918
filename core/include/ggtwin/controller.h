// Role "controller": turns what the robot sees and feels into a command, every cycle.
#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <string>

#include "ggtwin/grasp_detector.h"
#include "ggtwin/gripper.h"
#include "ggtwin/plugin.h"
#include "ggtwin/twist.h"

namespace ggtwin {

struct Observation {
  double time_s = 0.0;
  Eigen::Isometry3d T_base_tool = Eigen::Isometry3d::Identity();
  GripperState gripper;
  std::optional<Eigen::Vector3d> tool_force_n;  // Arm::tool_force_n(), where measured
  // Set on cycles where a new frame was detected.
  const DepthFrame* frame = nullptr;
  const Detection* detection = nullptr;
};

enum class GripperCommandKind { none, velocity, width };

// Where an attempt stands, for protocols that judge it (the lift test starts when a
// controller enters `lift`) and for logs. Every controller reports one.
enum class AttemptStage { approach, close, lift, done };
const char* to_string(AttemptStage stage);

// How the arm is to execute a command's twist.
enum class MotionKind {
  // Cartesian velocity control: the controller servoes the twist itself.
  velocity,
  // The twist of a move to a pose that the arm's own position controller would make
  // (a real arm's move-to-pose, as the paper's open loop makes to its pre-grasp pose).
  // The twin's kinematic-error model (paper Sec. VI-D) distorts only velocity control.
  pose_move,
};

struct ControlCommand {
  Twist v_base_tool;
  MotionKind motion = MotionKind::velocity;
  GripperCommandKind gripper = GripperCommandKind::none;
  double gripper_value = 0.0;          // m/s for velocity, m for width
  double gripper_force_limit_n = 0.0;  // for width commands
  bool finished = false;               // the attempt is over (grasped and lifted, or gave up)
  std::string phase;                   // human-readable state, e.g. "approach"
  AttemptStage stage = AttemptStage::approach;
  // Whether the controller still looks at frames; when false the loop neither grabs
  // nor detects (an open-loop controller needs one frame, a closed loop stops at the
  // camera's minimum range), which saves rendering and inference in the twin.
  bool wants_frames = true;
  // The grasp the controller is going for, once it has one (logs, reports): in the
  // base frame, and in the pixels of the frame it last updated it from.
  std::optional<WorldGrasp> target;
  std::optional<ImageGrasp> target_px;
  // Why the attempt ended without a grasp, when the controller gave up ("" otherwise).
  std::string gave_up_reason;
};

class Controller : public Plugin {
 public:
  ~Controller() override;
  // Starts a new attempt (resets internal state); `seed` drives any randomness.
  virtual void begin_attempt(std::uint64_t seed);
  virtual ControlCommand update(const Observation& observation) = 0;
};

}  // namespace ggtwin
