// A sim_world Rig with sim_arm and sim_gripper loaded through the real plugin loader,
// for the robot suites: stepping, a straight move of the tool, the finger bodies and a
// scripted top-down grasp (objects: test_box.h).
#pragma once

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

#include "ggtwin/plugin_registry.h"
#include "ggtwin/rig.h"
#include "ggtwin/scenario.h"
#include "ggtwin/sim/lift_test.h"
#include "ggtwin/sim/physics_world.h"
#include "test_box.h"

namespace ggtwin::test {

using ggtwin::sim::PhysicsWorld;

inline const ggtwin::PluginRegistry& plugins() {
  static const ggtwin::PluginRegistry r = ggtwin::PluginRegistry::discover();
  return r;
}

// A sim_world (no objects) with sim_arm and sim_gripper; the tool starts top-down at
// `start` (world frame), fingers open 70 mm.
class SimRig {
 public:
  explicit SimRig(const Eigen::Vector3d& start, const std::string& extra_arm = "",
                  const std::string& gripper = "sim_gripper")
      : scenario_(ggtwin::parse_scenario("protocol: {kind: smoke}\n"
                                         "world: {plugin: sim_world, placement: none}\n"
                                         "arm: {plugin: sim_arm, start_xyz_m: [" +
                                             std::to_string(start.x()) + ", " +
                                             std::to_string(start.y()) + ", " +
                                             std::to_string(start.z()) + "]" + extra_arm +
                                             "}\n"
                                             "gripper: " +
                                             gripper + "\n",
                                         "sim_rig.yaml")),
        rig_(std::make_unique<ggtwin::Rig>(scenario_, plugins(), 1)) {}
  ggtwin::Rig& rig() { return *rig_; }
  PhysicsWorld& world() { return *dynamic_cast<PhysicsWorld*>(rig_->world()); }
  void run(double seconds) {
    const int n = static_cast<int>(std::lround(seconds / world().step_s()));
    for (int i = 0; i < n; ++i) world().step();
  }
  // Moves the tool straight at `speed` to height z (world frame); returns the final z.
  double move_to_z(double z, double speed) {
    auto& arm = rig_->arm();
    for (int i = 0; i < 5000; ++i) {
      const double dz = z - arm.T_base_tool().translation().z();
      if (std::abs(dz) < 5e-4) break;
      ggtwin::Twist v = ggtwin::Twist::zero();
      v.linear_mps.z() = std::clamp(4.0 * dz, -speed, speed);
      arm.command_twist(v);
      world().step();
    }
    arm.stop();
    return arm.T_base_tool().translation().z();
  }
  ggtwin::sim::FingerBodies fingers() { return ggtwin::sim::finger_bodies(*world().robot("mico")); }

 private:
  ggtwin::Scenario scenario_;
  std::unique_ptr<ggtwin::Rig> rig_;
};

// Scripted top-down grasp: descend, close, lift 10 cm, hold; the world's lift test.
inline ggtwin::sim::LiftOutcome scripted_grasp(SimRig& s, double grasp_tool_z) {
  s.move_to_z(grasp_tool_z, 0.05);
  auto& g = s.rig().gripper();
  g.command_width(0.0, 20.0);
  s.run(0.8);
  ggtwin::sim::LiftTest lift;
  lift.begin(s.world(), s.fingers());
  s.move_to_z(grasp_tool_z + 0.10, 0.05);
  s.run(0.5);
  return lift.end(s.world(), s.fingers());
}

}  // namespace ggtwin::test
