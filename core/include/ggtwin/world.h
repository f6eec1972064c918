// Role "world": the simulation service the sim camera, arm and gripper share. It owns
// simulated time; participants register to be advanced on every fixed step.
#pragma once

#include <functional>
#include <string>

#include "ggtwin/clock.h"
#include "ggtwin/plugin.h"

namespace ggtwin {

class World : public Plugin {
 public:
  using StepCallback = std::function<void(double dt_s)>;
  ~World() override;
  [[nodiscard]] virtual const Clock& clock() const = 0;
  [[nodiscard]] virtual double step_s() const = 0;
  // Advances simulated time by one fixed step, calling every participant.
  virtual void step() = 0;
  // Registers a participant (e.g. the sim arm integrating its velocity); returns an id.
  virtual int add_participant(std::string name, StepCallback callback) = 0;
  virtual void remove_participant(int id) = 0;
};

}  // namespace ggtwin
