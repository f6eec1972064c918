// Watches the grip through a lift. The lift test judges only the end, where an object
// held for 25 cm and then dropped and one the fingers never reached read the same ("no
// object touches the fingers"), though a drop after the grip held for part of the lift
// is a common failure of its own (counts in docs/design.md).
#pragma once

#include <algorithm>

namespace ggtwin::sim {

class LiftGripWatch {
 public:
  // A grip is both fingers' mean force at least this (N): a current-limited squeeze.
  explicit LiftGripWatch(double min_grip_force_n = 2.0) : min_force_n_(min_grip_force_n) {}

  void start(double tool_z_m) {
    start_z_m_ = tool_z_m;
    started_ = true;
    held_to_m_ = 0.0;
    gripping_ = false;
  }
  void update(double tool_z_m, bool in_contact, double grip_force_n) {
    if (!started_) return;
    gripping_ = in_contact && grip_force_n >= min_force_n_;
    if (gripping_) held_to_m_ = std::max(held_to_m_, tool_z_m - start_z_m_);
  }
  // How far the tool rose above where the lift began while the fingers gripped (m).
  [[nodiscard]] double held_to_m() const { return held_to_m_; }
  // Whether the fingers grip at the last update.
  [[nodiscard]] bool gripping() const { return gripping_; }

 private:
  double min_force_n_;
  double start_z_m_ = 0.0, held_to_m_ = 0.0;
  bool started_ = false, gripping_ = false;
};

}  // namespace ggtwin::sim
