// The household mug lying on its side is 80 mm across, wider than the KG-2's 70 mm: a
// top-down grasp can only pinch it at its shoulders, the pads meeting the body above
// its equator where its surface leans about 30 degrees from vertical (inside the
// friction cone of 0.8, at 39 degrees). The grasp here is the open-loop controller's:
// descend until the tool is pushed up by 2 N, close with 20 N, lift 25 cm at 0.15 m/s.
//
// Two faults of the twin once hid this grasp: the lift test read a compound's
// height from boxes turned with it (a mug lifted 9.5 cm read as 1 cm), and a finger
// capped at its free closing speed while pressing let go on a fast lift.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "ggtwin/sim/object_manifest.h"
#include "sim_rig.h"

namespace {

using ggtwin::test::SimRig;

struct PinchCase {
  double roll_deg;  // about the mug's axis before it settles (0, 180: onto its handle)
  double along_m;   // grasp centre along the axis from the mug's base
  double off_m;     // grasp centre off the settled axis, along the closing direction
};

// Moves the tool horizontally (world frame) until its origin is over `xy`.
void move_over(SimRig& s, const Eigen::Vector2d& xy) {
  auto& arm = s.rig().arm();
  for (int i = 0; i < 4000; ++i) {
    const Eigen::Vector2d d = xy - arm.T_base_tool().translation().head<2>();
    if (d.norm() < 3e-4) break;
    ggtwin::Twist v = ggtwin::Twist::zero();
    v.linear_mps.head<2>() = (4.0 * d).cwiseMax(-0.05).cwiseMin(0.05);
    arm.command_twist(v);
    s.world().step();
  }
  s.rig().arm().stop();
}

// Straight down until the tool is pushed up by stop_force_n; returns the tool's height.
double descend_until_pushed(SimRig& s, double stop_force_n) {
  auto& arm = s.rig().arm();
  for (int i = 0; i < 20000 && arm.T_base_tool().translation().z() > 0.01; ++i) {
    ggtwin::Twist v = ggtwin::Twist::zero();
    v.linear_mps.z() = -0.03;
    arm.command_twist(v);
    s.world().step();
    if (arm.tool_force_n() && arm.tool_force_n()->z() >= stop_force_n) break;
  }
  arm.stop();
  return arm.T_base_tool().translation().z();
}

ggtwin::sim::LiftOutcome pinch(const PinchCase& c, const std::string& gripper) {
  SimRig s(Eigen::Vector3d(0.45, 0.0, 0.20), "", gripper);
  const auto mug =
      ggtwin::sim::load_object_manifest(ggtwin::sim::default_objects_dir() / "household.yaml")
          .get("mug");
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = (Eigen::AngleAxisd(c.roll_deg * M_PI / 180.0, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();  // axis along world y, closing along world x
  T.translation() = Eigen::Vector3d(0.45, 0.0, 0.0405);
  s.world().add_object(mug, T);
  s.run(1.0);
  const Eigen::Isometry3d T_settled = s.world().objects().front().T_base_object;
  const Eigen::Vector3d centre = T_settled.translation() + c.along_m * T_settled.linear().col(2) +
                                 Eigen::Vector3d(c.off_m, 0, 0);
  move_over(s, centre.head<2>());
  const double grasp_z = descend_until_pushed(s, 2.0);
  s.rig().gripper().command_width(0.0, 20.0);
  s.run(0.8);
  ggtwin::sim::LiftTest lift;
  lift.begin(s.world(), s.fingers());
  s.move_to_z(grasp_z + 0.25, 0.15);
  s.run(0.5);
  return lift.end(s.world(), s.fingers());
}

int pinches_held(const std::string& gripper) {
  int held = 0;
  for (double roll : {0.0, 180.0, 270.0})
    for (double along : {0.030, 0.065})
      for (double off : {0.0, 0.004}) {
        const auto out = pinch({roll, along, off}, gripper);
        held += out.success;
        // It rested on the table: its lowest point rose as far as it did (read from its
        // bounding box turned with it, 8 cm less for the mug on its handle).
        if (out.success) {
          EXPECT_GT(out.height_m, out.lift_m - 0.012)
              << "roll " << roll << ", " << along << " m along, " << off << " m off";
        }
        std::printf(
            "roll %3.0f deg, %2.0f mm along, %1.0f mm off: %s (lifted %.0f mm, lowest point %.0f "
            "mm up)\n",
            roll, along * 1e3, off * 1e3, out.reason.c_str(), out.lift_m * 1e3, out.height_m * 1e3);
      }
  return held;
}

// Most of these pinches hold; the bound leaves a margin below the measured count
// (docs/design.md) for attempt-level chaos.
TEST(ShoulderPinch, LiftsTheMugLyingOnItsSide) {
  const int held = pinches_held("sim_gripper");
  std::printf("side-lying mug held in %d of 12 shoulder pinches\n", held);
  EXPECT_GE(held, 8);
}

// With the finger capped at its free closing speed while it presses (press_rate_mps =
// max_rate_mps), the pads slide up the shoulders on the lift and few pinches hold
// (counts in docs/design.md).
TEST(ShoulderPinch, IsLostOnTheLiftByAFingerThatCannotFollowTheObjectIn) {
  const int held = pinches_held("{plugin: sim_gripper, press_rate_mps: 0.1}");
  std::printf("held in %d of 12 with the finger capped at 0.1 m/s\n", held);
  EXPECT_LE(held, 4);
}

}  // namespace
