// Role "gripper": a two-finger gripper (KG-2 and others).
#pragma once

#include "ggtwin/gripper_geometry.h"
#include "ggtwin/plugin.h"

namespace ggtwin {

struct GripperState {
  double width_m = 0.0;       // opening between the fingertips
  double max_width_m = 0.0;   // configured limit
  bool in_contact = false;    // a finger touches something
  double grip_force_n = 0.0;  // normal force on the fingers (0 where not measured)
};

// Threads: one thread configures a gripper, commands it and reads it (the control
// loop's; parallel attempts each have their own rig and plugins). In the twin that same
// thread steps the world, so a world participant's callback never runs beside state()
// or a command; a real driver's own command thread does, and shares its state with
// them behind a mutex.
class Gripper : public Plugin {
 public:
  ~Gripper() override;
  [[nodiscard]] virtual GripperState state() const = 0;
  // Opening velocity (positive opens), limited by the plugin.
  virtual void command_velocity(double width_rate_mps) = 0;
  // Drive toward an opening; closing stops at force_limit_n.
  virtual void command_width(double width_m, double force_limit_n) = 0;
  // The hand's shape and limits (gripper_geometry.h), fixed once configured. The
  // default is the KG-2's fingers at state().max_width_m: a plugin for other fingers
  // overrides it, or the detector and protocols plan for the wrong hand.
  [[nodiscard]] virtual GripperGeometry geometry() const;
};

}  // namespace ggtwin
