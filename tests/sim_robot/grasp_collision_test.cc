// FCL grasp checks: the Mico's KG-2 boxes against a box on the table, at known free
// and colliding poses, and approach sweeps that report the first part and distance.
#include "ggtwin/sim/grasp_collision.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "bare_bullet_world.h"
#include "ggtwin/error.h"
#include "ggtwin/sim/bullet_world.h"
#include "test_box.h"

namespace {

using ggtwin::sim::GraspCollisionChecker;

const ggtwin::sim::RobotModel& mico() {
  static const auto m = ggtwin::sim::RobotModel::from_urdf_file(ggtwin::test::robot_urdf());
  return m;
}

Eigen::Isometry3d top_down(double x, double y, double z) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(x, y, z);
  return T;
}

using ggtwin::test::box;

// A 40 mm cube on the table at (0.45, 0), and the table.
GraspCollisionChecker cube_scene() {
  GraspCollisionChecker c(mico());
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(0.45, 0.0, 0.02);
  c.add_object(7, box(Eigen::Vector3d::Constant(0.04)), T);
  c.add_table(0.0);
  return c;
}

TEST(GraspCollision, GripperBoxesFollowTheUrdfAndTheOpening) {
  const GraspCollisionChecker c(mico());
  const auto boxes = c.gripper_boxes(0.07);
  ASSERT_EQ(boxes.size(), 4U);  // two pads, palm, camera housing
  EXPECT_EQ(boxes[0].part, "finger_left");
  EXPECT_EQ(boxes[1].part, "finger_right");
  EXPECT_EQ(boxes[2].part, "palm");
  // Inner pad faces 70 mm apart along tool x.
  EXPECT_NEAR(boxes[0].T_tool_box.translation().x() - 0.5 * boxes[0].size_m.x(), 0.035, 1e-9);
  EXPECT_NEAR(boxes[1].T_tool_box.translation().x() + 0.5 * boxes[1].size_m.x(), -0.035, 1e-9);
}

TEST(GraspCollision, OpenFingersAroundTheCubeAreFree) {
  const auto c = cube_scene();
  EXPECT_FALSE(c.check_pose(top_down(0.45, 0.0, 0.025), 0.07).collides);
  const auto sweep = c.check_approach(top_down(0.45, 0.0, 0.025), 0.07, 0.15);
  EXPECT_FALSE(sweep.collides) << sweep.part;
}

TEST(GraspCollision, FingersNarrowerThanTheCubeCollide) {
  const auto c = cube_scene();
  const auto hit = c.check_pose(top_down(0.45, 0.0, 0.025), 0.03);
  ASSERT_TRUE(hit.collides);
  EXPECT_EQ(hit.part, "finger_left");
  EXPECT_EQ(hit.object_id, 7);
  EXPECT_EQ(hit.object_name, "test_box");
}

TEST(GraspCollision, FingertipsBelowTheTableTopCollideWithTheTable) {
  const auto c = cube_scene();
  const auto hit = c.check_pose(top_down(0.30, 0.0, 0.002), 0.07);  // tips 3 mm under
  ASSERT_TRUE(hit.collides);
  EXPECT_EQ(hit.object_name, "table");
  EXPECT_EQ(hit.object_id, -1);
}

TEST(GraspCollision, TallObjectBetweenTheFingersHitsThePalm) {
  GraspCollisionChecker c(mico());
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(0.45, 0.0, 0.05);
  c.add_object(1, box(Eigen::Vector3d(0.02, 0.02, 0.10)), T);
  const auto hit = c.check_pose(top_down(0.45, 0.0, 0.025), 0.07);
  ASSERT_TRUE(hit.collides);
  EXPECT_EQ(hit.part, "palm");
}

TEST(GraspCollision, ApproachOffCentreLandsARightFingerOnTheCubeTop) {
  const auto c = cube_scene();
  // Centre 40 mm off in +x: the right pad (x in [c-47, c-35] mm) is above the cube.
  const auto hit = c.check_approach(top_down(0.49, 0.0, 0.025), 0.07, 0.10, 0.002);
  ASSERT_TRUE(hit.collides);
  EXPECT_EQ(hit.part, "finger_right");
  // Tips (5 mm below the tool) reach the cube top (z = 0.04) at tool z = 0.045: 80 mm
  // down from the pre-grasp at 0.125.
  EXPECT_NEAR(hit.travelled_m, 0.080, 0.0021);
  EXPECT_NEAR(hit.remaining_m, 0.020, 0.0021);
}

TEST(GraspCollision, WorldObjectsConvertFromBulletShapes) {
  ggtwin::sim::BulletWorld world;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(0.45, 0.0, 0.02);
  const int id = world.add_object(box(Eigen::Vector3d::Constant(0.04)), T);
  ggtwin::sim::ObjectSpec ball;
  ball.name = "ball";
  ball.mass_kg = 0.05;
  ggtwin::sim::ShapePart p;
  p.kind = ggtwin::sim::ShapePart::Kind::sphere;
  p.radius_m = 0.02;
  ball.parts.push_back(p);
  T.translation() = Eigen::Vector3d(0.35, 0.10, 0.02);
  world.add_object(ball, T);
  GraspCollisionChecker c(mico());
  c.add_world(world);
  EXPECT_EQ(c.obstacle_count(), 3);
  EXPECT_FALSE(c.check_pose(top_down(0.45, 0.0, 0.025), 0.07).collides);
  const auto hit = c.check_pose(top_down(0.45, 0.0, 0.025), 0.03);
  ASSERT_TRUE(hit.collides);
  EXPECT_EQ(hit.object_id, id);
  EXPECT_FALSE(c.check_pose(top_down(0.35, 0.10, 0.025), 0.07).collides);
  EXPECT_EQ(c.check_pose(top_down(0.35, 0.10, 0.025), 0.03).object_name, "ball");
}

}  // namespace

namespace {

ggtwin::sim::GripperLinks franka_links() {
  ggtwin::sim::GripperLinks l;
  l.left_finger_joint = "franka_finger_joint1";
  l.right_finger_joint = "franka_finger_joint2";
  l.camera_link = "";
  return l;
}

const ggtwin::sim::RobotModel& franka() {
  static const auto m = ggtwin::sim::RobotModel::from_urdf_file(
      std::filesystem::path(GGTWIN_SOURCE_DIR) / "robots/franka_hand/franka_hand.urdf");
  return m;
}

// The Franka-class body carries no tool frame: its 200 x 60 x 60 mm box sits on the
// link above it. With the hand's root named, the body is the palm; without, the tool
// link's own shapes (none) are.
TEST(GraspCollision, ThePalmIsEveryLinkFixedBetweenTheHandsRootAndTheTool) {
  auto links = franka_links();
  EXPECT_EQ(GraspCollisionChecker(franka(), links).gripper_boxes(0.08).size(), 2U);  // pads
  links.palm_root_link = "franka_hand_flange";
  const auto boxes = GraspCollisionChecker(franka(), links).gripper_boxes(0.08);
  ASSERT_EQ(boxes.size(), 3U);
  EXPECT_EQ(boxes[2].part, "palm");
  EXPECT_NEAR(boxes[2].size_m.x(), 0.2, 1e-12);
  // 103.4 mm above the tool point, the body's centre 30 mm above its face.
  EXPECT_NEAR(boxes[2].T_tool_box.translation().z(), -0.1034 + 0.03, 1e-9);
}

TEST(GraspCollision, APalmRootNotFixedAboveTheToolIsRefused) {
  auto links = franka_links();
  links.palm_root_link = "franka_finger1";  // below a prismatic joint
  EXPECT_THROW(GraspCollisionChecker(franka(), links), ggtwin::InputError);
}

}  // namespace
