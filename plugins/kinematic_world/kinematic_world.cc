// World "kinematic_world": simulated time in fixed steps and nothing else, for rigs
// whose sim plugins integrate their own kinematics (no contact physics).
#include <vector>

#include "ggtwin/error.h"
#include "ggtwin/world.h"

namespace {

class KinematicWorld final : public ggtwin::World {
 public:
  void configure(const ggtwin::PluginContext& ctx) override {
    step_s_ = ctx.params.get_double("step_s", 0.001, "fixed step of simulated time, at most 0.1 s");
    if (!(step_s_ > 0.0 && step_s_ <= 0.1))
      ctx.params.fail("step_s", "step_s must be in (0, 0.1] s");
    clock_.reset();
  }
  [[nodiscard]] const ggtwin::Clock& clock() const override { return clock_; }
  [[nodiscard]] double step_s() const override { return step_s_; }
  void step() override {
    for (auto& p : participants_) p.callback(step_s_);
    clock_.advance(step_s_);
  }
  int add_participant(std::string name, StepCallback callback) override {
    participants_.push_back({next_id_, std::move(name), std::move(callback)});
    return next_id_++;
  }
  void remove_participant(int id) override {
    std::erase_if(participants_, [id](const Participant& p) { return p.id == id; });
  }
  void cleanup() override { participants_.clear(); }

 private:
  struct Participant {
    int id;
    std::string name;
    StepCallback callback;
  };
  ggtwin::SimClock clock_;
  double step_s_ = 0.001;
  std::vector<Participant> participants_;  // stepped in registration order: deterministic
  int next_id_ = 1;
};

}  // namespace

GGTWIN_REGISTER_PLUGIN(KinematicWorld, "kinematic_world", "world",
                       "fixed-step simulated time for kinematic sim plugins (no contact physics)")
