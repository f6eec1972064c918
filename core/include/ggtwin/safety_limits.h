// Safety limits applied to every arm command in the control loop, whatever plugin plays
// the arm: a bound on the tool's linear and angular speed (norm and per axis), a
// workspace box the tool may not leave, and an armed state (disarmed: only zero passes).
// Configured from a scenario's top-level `safety:` map.
#pragma once

#include <Eigen/Geometry>
#include <optional>

#include "ggtwin/params.h"
#include "ggtwin/twist.h"

namespace ggtwin {

struct SafetyConfig {
  double max_linear_mps = 0.5;     // norm of the tool's linear velocity
  double max_angular_radps = 3.0;  // norm of the tool's angular velocity
  double max_axis_linear_mps = 0.5;
  double max_axis_angular_radps = 3.0;
  // Box on the tool position (base frame); unset: no workspace bound.
  std::optional<Eigen::AlignedBox3d> workspace_base_m;
  // How far ahead a command is assumed to act when checking the box: the larger of
  // this and the control period (a hardware watchdog may repeat a command that long).
  double lookahead_s = 0.05;
  bool armed = true;  // false: a dry run, the arm is only ever sent zero
};

// Reads the `safety:` map (every key optional); bad values or unknown keys are a
// ConfigError at file:line:col.
SafetyConfig parse_safety_config(const Params& safety);

class SafetyLimits {
 public:
  explicit SafetyLimits(SafetyConfig config = {});

  void arm() { armed_ = true; }
  void disarm() { armed_ = false; }
  [[nodiscard]] bool armed() const { return armed_; }
  [[nodiscard]] const SafetyConfig& config() const { return config_; }

  // The command that may be sent: zero when disarmed or not finite; speeds clipped to
  // the limits; per axis, a linear velocity that would carry the tool (at p_base_tool_m)
  // out of the box within the lookahead is cut to reach the face, and a tool already
  // outside may only move back in. `period_s` is the control period.
  [[nodiscard]] Twist limit(const Twist& v_base_tool, const Eigen::Vector3d& p_base_tool_m,
                            double period_s) const;

 private:
  SafetyConfig config_;
  bool armed_ = true;
};

}  // namespace ggtwin
