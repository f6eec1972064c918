// One control cycle, the same in simulation and on hardware: advance time (a world
// step, or wait for the next tick of the wall clock), move the camera with the arm,
// grab, detect on a new frame, ask the controller, send its command.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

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
  // Hooks for experiments that change what the loop passes on (the twin's kinematic
  // error, what-if replays), each kind called in the order added: `frame` on a new
  // frame before the detector sees it, `detection` on its detection before the
  // controller, `observation` on what the controller is given, `command` on the
  // controller's command before the safety limits. None by default: on hardware the
  // loop passes everything on as it is.
  void add_frame_hook(std::function<void(DepthFrame&)> hook) {
    frame_hooks_.push_back(std::move(hook));
  }
  void add_detection_hook(std::function<void(Detection&)> hook) {
    detection_hooks_.push_back(std::move(hook));
  }
  void add_observation_hook(std::function<void(Observation&)> hook) {
    observation_hooks_.push_back(std::move(hook));
  }
  void add_command_hook(std::function<void(ControlCommand&)> hook) {
    command_hooks_.push_back(std::move(hook));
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
  std::vector<std::function<void(DepthFrame&)>> frame_hooks_;
  std::vector<std::function<void(Detection&)>> detection_hooks_;
  std::vector<std::function<void(Observation&)>> observation_hooks_;
  std::vector<std::function<void(ControlCommand&)>> command_hooks_;
};

}  // namespace ggtwin
