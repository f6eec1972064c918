#include "ggtwin/control_loop.h"

#include <chrono>
#include <cmath>
#include <thread>

#include "ggtwin/error.h"

namespace ggtwin {

ControlLoop::ControlLoop(Rig& rig, double control_rate_hz)
    : rig_(rig), period_s_(1.0 / control_rate_hz), safety_(rig.scenario().safety) {
  if (!(control_rate_hz > 0.0) || !std::isfinite(control_rate_hz)) {
    throw InputError("control rate must be a positive number of Hz");
  }
  next_tick_s_ = rig_.clock().now_s();
}

void ControlLoop::advance_time() {
  next_tick_s_ += period_s_;
  if (World* w = rig_.world()) {
    // Fixed world steps until the next control tick (the world's step divides the period).
    while (w->clock().now_s() + 0.5 * w->step_s() < next_tick_s_) w->step();
    return;
  }
  const double wait_s = next_tick_s_ - rig_.clock().now_s();
  if (wait_s > 0.0) std::this_thread::sleep_for(std::chrono::duration<double>(wait_s));
}

CycleReport ControlLoop::cycle() {
  advance_time();
  CycleReport r;
  Arm& arm = rig_.arm();
  DepthCamera& camera = rig_.camera();
  camera.set_mount_pose(arm.T_base_camera());
  r.time_s = rig_.clock().now_s();
  if (wants_frames_) r.frame = camera.grab();
  r.new_frame = r.frame.has_value();
  if (r.frame) {
    // A frame the detector cannot use (all invalid: closer than the camera's minimum
    // range, say) is not the end of an attempt: the controller keeps its last target.
    for (const auto& hook : frame_hooks_) hook(*r.frame);
    try {
      r.detection = rig_.detector().detect(*r.frame);
      for (const auto& hook : detection_hooks_) hook(*r.detection);
    } catch (const InputError& e) {
      r.detection_error = e.what();
    }
  }

  Observation obs;
  obs.time_s = r.time_s;
  obs.T_base_tool = arm.T_base_tool();
  obs.gripper = rig_.gripper().state();
  obs.tool_force_n = arm.tool_force_n();
  obs.frame = r.frame ? &*r.frame : nullptr;
  obs.detection = r.detection ? &*r.detection : nullptr;
  for (const auto& hook : observation_hooks_) hook(obs);
  r.command = rig_.controller().update(obs);
  wants_frames_ = r.command.wants_frames;
  for (const auto& hook : command_hooks_) hook(r.command);
  // Limits apply whatever the controller asked; the report keeps what was sent.
  r.command.v_base_tool =
      safety_.limit(r.command.v_base_tool, obs.T_base_tool.translation(), period_s_);
  arm.command_twist(r.command.v_base_tool);
  Gripper& gripper = rig_.gripper();
  switch (r.command.gripper) {
    case GripperCommandKind::none:
      break;
    case GripperCommandKind::velocity:
      gripper.command_velocity(r.command.gripper_value);
      break;
    case GripperCommandKind::width:
      gripper.command_width(r.command.gripper_value, r.command.gripper_force_limit_n);
      break;
  }
  if (r.command.finished) arm.stop();
  return r;
}

}  // namespace ggtwin
