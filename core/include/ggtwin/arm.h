// Role "arm": Cartesian velocity control of the end effector (simulated or real Mico).
#pragma once

#include <Eigen/Geometry>
#include <optional>

#include "ggtwin/plugin.h"
#include "ggtwin/twist.h"

namespace ggtwin {

class Arm : public Plugin {
 public:
  ~Arm() override;
  // Pose of the tool frame (between the closed fingertips) in the base frame.
  [[nodiscard]] virtual Eigen::Isometry3d T_base_tool() const = 0;
  // Pose of the wrist camera's optical frame in the base frame.
  [[nodiscard]] virtual Eigen::Isometry3d T_base_camera() const = 0;
  // Commands the tool's velocity (base frame); limits are the plugin's to enforce.
  virtual void command_twist(const Twist& v_base_tool) = 0;
  // Zero velocity now.
  virtual void stop() = 0;
  // Force the surroundings exert on the end effector (wrist, palm, fingers, camera), in
  // the base frame, as the Mico's driver estimates it (its tool_wrench); nothing where
  // the arm does not measure it.
  [[nodiscard]] virtual std::optional<Eigen::Vector3d> tool_force_n() const;
};

}  // namespace ggtwin
