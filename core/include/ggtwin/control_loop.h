// One control cycle, the same in simulation and on hardware: advance time (a world
// step, or wait for the next tick of the wall clock), move the camera with the arm,
// grab, detect on a new frame, ask the controller, send its command.
#pragma once

#include <optional>
#include <string>

#include "ggtwin/controller.h"
#include "ggtwin/rig.h"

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

 private:
  void advance_time();
  Rig& rig_;
  double period_s_;
  double next_tick_s_ = 0.0;
};

}  // namespace ggtwin
