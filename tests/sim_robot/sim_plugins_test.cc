// The sim_arm and sim_gripper plugins through the real plugin loader, in a sim_world
// Rig built from a scenario: Cartesian twist tracking, the wrist camera pose, the
// gripper closing to a width and stalling on an object with contact, a scripted
// top-down grasp that lifts a box (the world's lift test), the same grasp 10 mm too
// high over a thin object failing, and the refusal of a non-physics world.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "ggtwin/error.h"
#include "ggtwin/plugin_registry.h"
#include "ggtwin/rig.h"
#include "ggtwin/scenario.h"
#include "ggtwin/sim/bullet_world.h"
#include "sim_rig.h"

namespace {

using ggtwin::test::box;
using ggtwin::test::plugins;
using ggtwin::test::scripted_grasp;
using ggtwin::test::SimRig;

TEST(SimArm, TracksACartesianTwistAndCarriesTheWristCamera) {
  SimRig s(Eigen::Vector3d(0.45, 0.0, 0.20));
  auto& arm = s.rig().arm();
  const Eigen::Isometry3d T0 = arm.T_base_tool();
  EXPECT_LT((T0.translation() - Eigen::Vector3d(0.45, 0.0, 0.20)).norm(), 1e-4);
  EXPECT_LT((T0.linear().col(2) - Eigen::Vector3d(0, 0, -1)).norm(), 1e-4);
  // Camera: 80 mm above the fingertips, tilted towards the gripper axis.
  const Eigen::Isometry3d T_tool_cam = T0.inverse() * arm.T_base_camera();
  EXPECT_NEAR(T_tool_cam.translation().z(), -0.08, 1e-6);
  EXPECT_LT(T_tool_cam.translation().y() * T_tool_cam.linear().col(2).y(), 0.0);
  ggtwin::Twist v = ggtwin::Twist::zero();
  v.linear_mps = Eigen::Vector3d(0.03, 0.02, -0.04);
  v.angular_radps = Eigen::Vector3d(0, 0, 0.2);
  arm.command_twist(v);
  s.run(1.0);
  arm.stop();
  const Eigen::Isometry3d T1 = arm.T_base_tool();
  const Eigen::Vector3d moved = T1.translation() - T0.translation();
  EXPECT_LT((moved - v.linear_mps).norm(), 0.1 * v.linear_mps.norm()) << moved.transpose();
  const Eigen::AngleAxisd turn(T1.linear() * T0.linear().transpose());
  EXPECT_NEAR((turn.angle() * turn.axis()).z(), 0.2, 0.02);
  // Stop holds the pose.
  s.run(0.5);
  EXPECT_LT((arm.T_base_tool().translation() - T1.translation()).norm(), 0.003);
}

TEST(SimArm, SpeedIsClippedToTheLimit) {
  SimRig s(Eigen::Vector3d(0.45, 0.0, 0.15), ", max_linear_mps: 0.05");
  auto& arm = s.rig().arm();
  const Eigen::Vector3d p0 = arm.T_base_tool().translation();
  ggtwin::Twist v = ggtwin::Twist::zero();
  v.linear_mps = Eigen::Vector3d(0, 0, 1.0);
  arm.command_twist(v);
  s.run(1.0);
  const Eigen::Vector3d moved = arm.T_base_tool().translation() - p0;
  EXPECT_NEAR(moved.z(), 0.05, 0.006);
  EXPECT_LT(moved.head<2>().norm(), 0.005);
}

// Descends at 20 mm/s for at most max_steps physics steps, until the tool is pushed up
// with force_n; returns the largest upward tool force seen.
double descend_until_pushed_back(SimRig& s, double force_n, int max_steps) {
  auto& arm = s.rig().arm();
  ggtwin::Twist down = ggtwin::Twist::zero();
  down.linear_mps.z() = -0.02;
  double peak_z = 0.0;
  for (int i = 0; i < max_steps && peak_z < force_n; ++i) {
    arm.command_twist(down);
    s.world().step();
    peak_z = std::max(peak_z, arm.tool_force_n()->z());
  }
  return peak_z;
}

// The tool wrench: nothing in free air; pressing the fingertips onto a box on the table
// pushes the tool up by about the force it takes, and lifting clear ends it.
TEST(SimArm, FeelsObjectsPushingTheToolBack) {
  SimRig s(Eigen::Vector3d(0.45, 0.0, 0.06));
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(0.45, 0.0, 0.02);
  s.world().add_object(box(Eigen::Vector3d(0.04, 0.04, 0.04), 0.1), T);
  s.rig().gripper().command_width(0.02, 20.0);  // fingertips over the box's top face
  s.run(0.5);
  auto& arm = s.rig().arm();
  ASSERT_TRUE(arm.tool_force_n().has_value());
  EXPECT_LT(arm.tool_force_n()->norm(), 0.05);
  EXPECT_GE(descend_until_pushed_back(s, 2.0, 240), 2.0);
  EXPECT_GT(arm.T_base_tool().translation().z(), 0.035);  // stopped on the box (top 0.04)
  arm.stop();
  s.move_to_z(0.10, 0.05);
  s.run(0.2);
  EXPECT_LT(arm.tool_force_n()->norm(), 0.05);
}

// The wrist feels the whole hand: the 2F-85-class fingers hang from the hand's body, not
// from its tool link, and their tips landing on a slab must push the tool back too.
TEST(SimArm, FeelsALinkageHandsFingertipsPushingTheToolBack) {
  SimRig s(Eigen::Vector3d(0.45, 0.0, 0.08), "",
           std::string("{plugin: sim_gripper, description: ") + GGTWIN_SOURCE_DIR +
               "/robots/robotiq_2f85/gripper.yaml}");
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(0.45, 0.0, 0.02);
  s.world().add_object(box(Eigen::Vector3d(0.2, 0.2, 0.04), 2.0), T);  // top at 0.04
  s.run(0.5);
  auto& arm = s.rig().arm();
  ASSERT_TRUE(arm.tool_force_n().has_value());
  EXPECT_LT(arm.tool_force_n()->norm(), 0.05);
  EXPECT_GE(descend_until_pushed_back(s, 2.0, 480), 2.0);
  arm.stop();
  // Stopped by the fingertips on the slab, the tool point still above its top.
  EXPECT_GT(arm.T_base_tool().translation().z(), 0.04);
}

TEST(SimArm, RefusesAWorldWithoutPhysicsNamingTheRole) {
  const ggtwin::Scenario sc = ggtwin::parse_scenario(
      "protocol: {kind: smoke}\nworld: kinematic_world\narm: sim_arm\n", "no_physics.yaml");
  try {
    ggtwin::Rig rig(sc, plugins(), 1);
    FAIL() << "sim_arm accepted a kinematic world";
  } catch (const ggtwin::ConfigError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("sim_arm"), std::string::npos) << msg;
    EXPECT_NE(msg.find("role 'arm'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("physics world"), std::string::npos) << msg;
  }
}

TEST(SimGripper, ClosesToACommandedWidthWithoutContact) {
  SimRig s(Eigen::Vector3d(0.45, 0.0, 0.20));
  auto& g = s.rig().gripper();
  EXPECT_NEAR(g.state().width_m, 0.07, 1e-6);
  EXPECT_NEAR(g.state().max_width_m, 0.07, 1e-12);
  g.command_width(0.03, 20.0);
  s.run(1.0);
  EXPECT_NEAR(g.state().width_m, 0.03, 0.002);
  EXPECT_FALSE(g.state().in_contact);
  g.command_velocity(0.05);  // opens, and stops at the maximum opening
  s.run(1.5);
  EXPECT_NEAR(g.state().width_m, 0.07, 0.002);
}

// Free of contact the fingers close at max_rate_mps (0.1 m/s of opening), not at the
// faster rate a finger pressing on an object may follow it in (press_rate_mps).
TEST(SimGripper, ClosesFreelyAtItsRateNotAtThePressRate) {
  SimRig s(Eigen::Vector3d(0.45, 0.0, 0.20));
  auto& g = s.rig().gripper();
  g.command_width(0.0, 20.0);
  s.run(0.2);
  EXPECT_NEAR(g.state().width_m, 0.05, 0.004);
}

TEST(SimGripper, RefusesAPressRateBelowItsClosingRate) {
  try {
    SimRig s(Eigen::Vector3d(0.45, 0.0, 0.20), "", "{plugin: sim_gripper, press_rate_mps: 0.05}");
    FAIL() << "sim_gripper accepted press_rate_mps below max_rate_mps";
  } catch (const ggtwin::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("press_rate_mps"), std::string::npos) << e.what();
  }
}

// A box on the table between the open fingers; closing stalls on it.
TEST(SimGripper, StopsOnAnObjectWithContactAndGripForce) {
  SimRig s(Eigen::Vector3d(0.45, 0.0, 0.025));
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(0.45, 0.0, 0.02);
  s.world().add_object(box(Eigen::Vector3d(0.04, 0.04, 0.04), 0.1), T);
  s.run(0.2);
  auto& g = s.rig().gripper();
  EXPECT_FALSE(g.state().in_contact);
  g.command_width(0.0, 15.0);
  s.run(1.0);
  const ggtwin::GripperState st = g.state();
  EXPECT_TRUE(st.in_contact);
  EXPECT_NEAR(st.width_m, 0.04, 0.003);
  EXPECT_GT(st.grip_force_n, 5.0);
  EXPECT_LT(st.grip_force_n, 25.0);
}

TEST(SimGrasp, TopDownGraspLiftsABox) {
  SimRig s(Eigen::Vector3d(0.45, 0.0, 0.12));
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(0.45, 0.0, 0.02);
  s.world().add_object(box(Eigen::Vector3d(0.04, 0.04, 0.04), 0.1), T);
  s.run(0.2);
  const auto out = scripted_grasp(s, 0.025);
  EXPECT_TRUE(out.success) << out.reason << " height " << out.height_m << " slip " << out.slip_m;
  EXPECT_TRUE(out.touches_left && out.touches_right);
  EXPECT_GT(out.lift_m, 0.08);
  EXPECT_LT(out.slip_m, 0.01);
}

// A thin flat object (10 mm tall): grasped at the right depth (fingertips 2.5 mm above
// the table) it is held; the same grasp 10 mm higher closes above it and lifts nothing.
TEST(SimGrasp, SameGraspTenMillimetresOffAThinObjectFails) {
  for (const double offset : {0.0, 0.010}) {
    SimRig s(Eigen::Vector3d(0.45, 0.0, 0.10));
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.translation() = Eigen::Vector3d(0.45, 0.0, 0.005);
    s.world().add_object(box(Eigen::Vector3d(0.03, 0.05, 0.010), 0.03), T);
    s.run(0.2);
    const auto out = scripted_grasp(s, 0.0075 + offset);  // fingertips 2.5 mm above the table
    if (offset == 0.0) {
      EXPECT_TRUE(out.success) << out.reason;
    } else {
      EXPECT_FALSE(out.success) << out.reason;
      EXPECT_LT(s.world().objects().front().T_base_object.translation().z(), 0.01);
    }
  }
}

}  // namespace

namespace {

TEST(SimWorldWithRobot, ResetIsRefusedWhileARobotIsSpawned) {
  SimRig s(Eigen::Vector3d(0.45, 0.0, 0.20));
  auto& world = dynamic_cast<ggtwin::sim::BulletWorld&>(s.world());
  EXPECT_THROW(world.reset(world.config()), ggtwin::InputError);
  ASSERT_TRUE(world.robot("mico") != nullptr);
  EXPECT_THROW(world.spawn_robot("mico", ggtwin::sim::RobotModel(world.robot("mico")->model())),
               ggtwin::InputError);
}

TEST(SimWorldWithRobot, EachWorldOwnsTheRobotsSpawnedIntoIt) {
  SimRig s(Eigen::Vector3d(0.45, 0.0, 0.20));
  const ggtwin::sim::RobotModel mico(s.world().robot("mico")->model());
  EXPECT_EQ(s.world().robot_names(), std::vector<std::string>{"mico"});
  {
    // Another world sees none of it, takes the same name, and goes with its robot.
    ggtwin::sim::BulletWorld other;
    EXPECT_TRUE(other.robot_names().empty());
    EXPECT_EQ(other.robot("mico"), nullptr);
    const auto spawned = other.spawn_robot("mico", ggtwin::sim::RobotModel(mico));
    EXPECT_EQ(other.robot("mico"), spawned);
    other.spawn_robot("second", ggtwin::sim::RobotModel(mico));
    EXPECT_EQ(other.robot_names(), (std::vector<std::string>{"mico", "second"}));
    other.remove_robot("second");
    EXPECT_EQ(other.robot("second"), nullptr);
    other.remove_robot("unknown");  // no-op
  }
  EXPECT_TRUE(s.world().robot("mico") != nullptr);
}

}  // namespace

namespace {

// Same scenario and commands twice: the same state hash, bit for bit, after 2,000 steps.
TEST(SimWorldWithRobot, SameCommandsGiveTheSameStateHash) {
  auto run_once = [] {
    SimRig s(Eigen::Vector3d(0.45, 0.0, 0.06));
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.translation() = Eigen::Vector3d(0.45, 0.0, 0.02);
    s.world().add_object(box(Eigen::Vector3d(0.04, 0.04, 0.04), 0.1), T);
    ggtwin::Twist v = ggtwin::Twist::zero();
    v.linear_mps = Eigen::Vector3d(0.0, 0.0, -0.02);
    s.rig().arm().command_twist(v);
    s.rig().gripper().command_width(0.0, 20.0);
    s.run(2000 * s.world().step_s());
    return s.world().state_hash();
  };
  EXPECT_EQ(run_once(), run_once());
}

}  // namespace
