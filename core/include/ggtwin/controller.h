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
  // Set on cycles where a new frame was detected.
  const DepthFrame* frame = nullptr;
  const Detection* detection = nullptr;
};

enum class GripperCommandKind { none, velocity, width };

struct ControlCommand {
  Twist v_base_tool;
  GripperCommandKind gripper = GripperCommandKind::none;
  double gripper_value = 0.0;          // m/s for velocity, m for width
  double gripper_force_limit_n = 0.0;  // for width commands
  bool finished = false;               // the attempt is over (grasped and lifted, or gave up)
  std::string phase;                   // human-readable state, e.g. "approach"
};

class Controller : public Plugin {
 public:
  ~Controller() override;
  // Starts a new attempt (resets internal state); `seed` drives any randomness.
  virtual void begin_attempt(std::uint64_t seed);
  virtual ControlCommand update(const Observation& observation) = 0;
};

}  // namespace ggtwin
