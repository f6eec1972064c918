// Declares kind "detector" but implements a gripper.
#include "ggtwin/gripper.h"

namespace {
class NotADetector final : public ggtwin::Gripper {
 public:
  [[nodiscard]] ggtwin::GripperState state() const override { return {}; }
  void command_velocity(double) override {}
  void command_width(double, double) override {}
};
}  // namespace

GGTWIN_REGISTER_PLUGIN(NotADetector, "test_wrong_kind", "detector",
                       "test: interface does not match kind")
