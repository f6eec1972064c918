// A plugin whose constructor throws: creation must fail with the message, not crash.
#include <stdexcept>

#include "ggtwin/arm.h"

namespace {
class ThrowingArm final : public ggtwin::Arm {
 public:
  ThrowingArm() { throw std::runtime_error("USB device /dev/kinova0 not present"); }
  [[nodiscard]] Eigen::Isometry3d T_base_tool() const override {
    return Eigen::Isometry3d::Identity();
  }
  [[nodiscard]] Eigen::Isometry3d T_base_camera() const override {
    return Eigen::Isometry3d::Identity();
  }
  void command_twist(const ggtwin::Twist&) override {}
  void stop() override {}
};
}  // namespace

GGTWIN_REGISTER_PLUGIN(ThrowingArm, "test_throwing_arm", "arm", "test: factory throws")
