// The arm's KG-2 fingers hold household items in good top-down grasps through a 10 cm
// lift: the marker (a cylinder on its side) closed across it anywhere near its centre
// of mass, the golf ball, the toothbrush, the die however it is turned. Without pad
// torsional friction the marker drops out of a third or more of the same grasps.
#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>
#include <BulletCollision/NarrowPhaseCollision/btPersistentManifold.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>

#include "ggtwin/sim/object_manifest.h"
#include "sim_rig.h"

namespace {

using ggtwin::test::scripted_grasp;
using ggtwin::test::SimRig;

ggtwin::sim::ObjectSpec household(const std::string& name) {
  return ggtwin::sim::load_object_manifest(ggtwin::sim::default_objects_dir() / "household.yaml")
      .get(name);
}

struct HoldCase {
  std::string object;
  double offset_m;  // along the object's x axis from the centre of mass
  double tool_z_m;  // where the fingers close (tool origin, world)
};

// The object lies with its x axis along world y, settles, and the tool, closing along
// world x, grasps it `offset_m` along that axis from the centre of mass.
ggtwin::sim::LiftOutcome grasp(const HoldCase& c, const std::string& gripper = "sim_gripper") {
  SimRig s(Eigen::Vector3d(0.45, 0.0, 0.15), "", gripper);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(0.45, -c.offset_m, 0.03);
  s.world().add_object(household(c.object), T);
  s.run(1.0);
  return scripted_grasp(s, c.tool_z_m);
}

// Closed across the marker at nine places along its axis, 10 mm apart around the centre
// of mass (the pads are 22 mm wide; the body spans -74..+46 mm of it).
int marker_holds(const std::string& gripper) {
  int held = 0;
  for (int i = -4; i <= 4; ++i) held += grasp({"marker", 0.01 * i, 0.0095}, gripper).success;
  return held;
}

TEST(FingerHold, HoldsTheMarkerAlongMostOfItsLength) {
  const int held = marker_holds("sim_gripper");
  std::printf("marker held in %d of 9 grasps\n", held);
  EXPECT_GE(held, 7);
}

// Two point contacts: the marker swings about the closing axis on the lift and drops
// out of a third to a half of the same grasps (6 of 9 held since the fingers follow an
// object in at press_rate_mps, 5 of 9 before, 3 of 9 while Bullet still dropped the
// pads' contacts after 0.56 mm of drift).
TEST(FingerHoldWithoutPadModel, DropsTheMarkerInAThirdOfTheGraspsOrMore) {
  const int held = marker_holds("{plugin: sim_gripper, finger_spinning_friction_m: 0.0}");
  std::printf("marker held in %d of 9 grasps without the pad model\n", held);
  EXPECT_LE(held, 6);
}

// The breaking threshold of the pads' contact manifolds after closing on the marker,
// the smallest over the manifolds that hold points (0 if none do).
double pad_breaking_threshold_m(const std::string& gripper) {
  SimRig s(Eigen::Vector3d(0.45, 0.0, 0.15), "", gripper);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(0.45, 0.0, 0.03);
  s.world().add_object(household("marker"), T);
  s.run(1.0);
  s.move_to_z(0.0095, 0.05);
  s.rig().gripper().command_width(0.0, 20.0);
  s.run(0.8);
  const auto f = s.fingers();
  btDispatcher& d = *s.world().dynamics().getDispatcher();
  double smallest = 0.0;
  for (int m = 0; m < d.getNumManifolds(); ++m) {
    const btPersistentManifold* pm = d.getManifoldByIndexInternal(m);
    const auto finger = [&f](const btCollisionObject* o) {
      return std::find(f.left.begin(), f.left.end(), o) != f.left.end() ||
             std::find(f.right.begin(), f.right.end(), o) != f.right.end();
    };
    if (pm->getNumContacts() == 0 || !(finger(pm->getBody0()) || finger(pm->getBody1()))) continue;
    const double t = static_cast<double>(pm->getContactBreakingThreshold());
    smallest = smallest == 0.0 ? t : std::min(smallest, t);
  }
  return smallest;
}

// Bullet's float GJK often finds no contact between millimetre shapes off the world's
// axes (tests/sim_world/bullet_gjk_scale_test.cc), so a squeezed grip rests on the
// points made while closing; the gripper keeps them until the bodies drift 4 mm, not
// Bullet's 0.56 mm for a pad (plugins/sim_gripper/NOTES.md).
TEST(FingerHold, PadContactsPersistToTheConfiguredDrift) {
  EXPECT_NEAR(pad_breaking_threshold_m("sim_gripper"), 0.004, 1e-9);
  EXPECT_NEAR(pad_breaking_threshold_m("{plugin: sim_gripper, pad_contact_breaking_m: 0.002}"),
              0.002, 1e-9);
  const double bullet =
      pad_breaking_threshold_m("{plugin: sim_gripper, pad_contact_breaking_m: 0}");
  EXPECT_GT(bullet, 0.0);
  EXPECT_LT(bullet, 0.001);
}

TEST(FingerHold, HoldsTheGolfBallAndTheToothbrush) {
  for (const char* name : {"golf_ball", "toothbrush"}) {
    const auto out = grasp({name, 0.0, 0.008});
    EXPECT_TRUE(out.success) << name << ": " << out.reason;
    EXPECT_TRUE(out.touches_left && out.touches_right) << name;
    EXPECT_GT(out.lift_m, 0.08) << name;
  }
}

// The 25 mm die, turned 0 to 90 degrees about the vertical between the closing fingers
// (on its faces, or wedged on two edges), low and higher in the pads. With the world's
// solver at 50 iterations the grip never converged and the die slid out of 5 of these
// 8 grasps on the lift.
TEST(FingerHold, HoldsTheDieHoweverItIsTurned) {
  for (double yaw_deg : {0.0, 20.0, 45.0, 90.0}) {
    for (double z : {0.006, 0.012}) {
      SimRig s(Eigen::Vector3d(0.45, 0.0, 0.15));
      Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
      T.linear() =
          Eigen::AngleAxisd(yaw_deg * M_PI / 180.0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
      T.translation() = Eigen::Vector3d(0.45, 0.0, 0.03);
      s.world().add_object(household("die"), T);
      s.run(1.0);
      const auto out = scripted_grasp(s, z);
      EXPECT_TRUE(out.success) << "turned " << yaw_deg << " deg, tool at " << z
                               << " m: " << out.reason;
    }
  }
}

// The 66 mm ball (centre 33 mm up) between flat vertical pads: a pad whose tip (5 mm
// past the tool origin) stays above the equator meets the ball at its tip, where the
// contact normal tilts up by asin((tip - 33 mm) / 33 mm) and the squeeze pushes the
// ball down. Friction (ball 0.8 x pad 1.0) holds it while that tilt stays under
// atan(0.8) = 39 degrees: held with the tool at 28 to 50 mm (tilt at most 24 degrees),
// squeezed out at 62 mm (44 degrees).
TEST(FingerHold, HoldsTheBallWhileThePadsMeetItInsideTheFrictionCone) {
  for (double z : {0.028, 0.035, 0.046, 0.050}) {
    const auto out = grasp({"ball", 0.0, z});
    EXPECT_TRUE(out.success) << "tool at " << z << " m: " << out.reason;
  }
  const auto high = grasp({"ball", 0.0, 0.062});
  EXPECT_FALSE(high.success) << "tool at 0.062 m: " << high.reason;
}

}  // namespace
