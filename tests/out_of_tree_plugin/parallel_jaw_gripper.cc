// A gripper plugin as a user would write one for new hardware: ggtwin headers only.
#include <algorithm>

#include "ggtwin/gripper.h"

namespace {
class ParallelJawGripper final : public ggtwin::Gripper {
 public:
  void configure(const ggtwin::PluginContext& ctx) override {
    max_width_m_ = ctx.params.get_double("max_width_m", 0.085);
    width_m_ = max_width_m_;
  }
  [[nodiscard]] ggtwin::GripperState state() const override {
    return {width_m_, max_width_m_, false, 0.0};
  }
  void command_velocity(double) override {}
  void command_width(double width_m, double) override {
    width_m_ = std::clamp(width_m, 0.0, max_width_m_);
  }

 private:
  double max_width_m_ = 0.085, width_m_ = 0.085;
};
}  // namespace

GGTWIN_REGISTER_PLUGIN(ParallelJawGripper, "out_of_tree_gripper", "gripper",
                       "example: a plugin built against an installed ggtwin")
