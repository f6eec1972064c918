// Drives a real arm plugin until it stops itself: the way a fault (a device error, a bad
// or frozen pose, a lost driver or master) must end a run.
#pragma once

#include <chrono>
#include <stdexcept>
#include <string>
#include <thread>

#include "ggtwin/arm.h"

namespace ggtwin::test {

// Commands `arm` forward at `speed_mps` and reads its pose, every 5 ms, until a call
// throws; the message, or "" when none came within `timeout_s`.
inline std::string move_arm_until_it_stops(Arm& arm, double speed_mps, double timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  Twist forward;
  forward.linear_mps = Eigen::Vector3d(speed_mps, 0.0, 0.0);
  while (std::chrono::steady_clock::now() < deadline) {
    try {
      arm.command_twist(forward);
      (void)arm.T_base_tool();
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return {};
}

}  // namespace ggtwin::test
