// Tells a frozen pose reading from a still arm: a reading that stays bit-for-bit the
// same for `timeout_s` while the arm is told to move faster than `min_speed_mps` is a
// sensor or driver that stopped updating, and a controller servoing on it would never
// see the arm arrive. Real readings carry encoder noise, so a moving arm's never repeat.
#pragma once

#include <array>
#include <chrono>
#include <optional>
#include <string>

namespace ggtwin::hw {

class FrozenReadingWatch {
 public:
  using Clock = std::chrono::steady_clock;
  FrozenReadingWatch(double timeout_s, double min_speed_mps)
      : timeout_s_(timeout_s), min_speed_mps_(min_speed_mps) {}

  // Feeds one reading (x, y, z and three angles) with the speed the arm is told to move
  // at; the fault, once the reading has been frozen for timeout_s, else empty.
  std::string update(const std::array<double, 6>& reading, double commanded_mps,
                     Clock::time_point now = Clock::now()) {
    const bool unchanged = previous_ && *previous_ == reading;
    previous_ = reading;
    if (!unchanged || !(commanded_mps > min_speed_mps_)) {
      unchanged_since_.reset();
      return {};
    }
    if (!unchanged_since_) unchanged_since_ = now;
    const double frozen_s = std::chrono::duration<double>(now - *unchanged_since_).count();
    if (frozen_s < timeout_s_) return {};
    return "the pose read has not changed for " + std::to_string(frozen_s) +
           " s while the arm was told to move at " + std::to_string(commanded_mps) +
           " m/s (a frozen reading)";
  }

 private:
  double timeout_s_;
  double min_speed_mps_;
  std::optional<std::array<double, 6>> previous_;
  std::optional<Clock::time_point> unchanged_since_;
};

}  // namespace ggtwin::hw
