// FCL grasp checks: the Mico's KG-2 boxes against a box on the table, at known free
// and colliding poses, and approach sweeps that report the first part and distance.
#include "ggtwin/sim/grasp_collision.h"

#include <BulletCollision/CollisionShapes/btSphereShape.h>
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

namespace {

// Two sliding fingers whose pads are upright cylinders (10 mm radius, 50 mm long,
// centred 25 mm below the tool point), on a bare hand.
const ggtwin::sim::RobotModel& cylinder_hand() {
  const auto finger = [](const std::string& k, const std::string& yaw) {
    return "<joint name=\"slide_" + k +
           "\" type=\"prismatic\"><parent link=\"tool\"/>"
           "<child link=\"pad_" +
           k + "\"/><origin rpy=\"0 0 " + yaw +
           "\"/>"
           "<axis xyz=\"1 0 0\"/><limit lower=\"0\" upper=\"0.04\" effort=\"50\" "
           "velocity=\"0.1\"/></joint><link name=\"pad_" +
           k +
           "\"><inertial><mass "
           "value=\"0.05\"/><inertia ixx=\"1e-5\" iyy=\"1e-5\" izz=\"1e-5\" ixy=\"0\" "
           "ixz=\"0\" iyz=\"0\"/></inertial><collision><origin xyz=\"0.01 0 -0.025\"/>"
           "<geometry><cylinder radius=\"0.01\" length=\"0.05\"/></geometry></collision>"
           "</link>";
  };
  static const auto m = ggtwin::sim::RobotModel::from_urdf_string(
      "<robot name=\"cylinder_hand\"><link name=\"tool\"><inertial><mass value=\"0.5\"/>"
      "<inertia ixx=\"1e-4\" iyy=\"1e-4\" izz=\"1e-4\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/>"
      "</inertial></link>" +
          finger("l", "0") + finger("r", "3.141592653589793") + "</robot>",
      "cylinder_hand.urdf");
  return m;
}

ggtwin::sim::GripperLinks cylinder_hand_links() {
  ggtwin::sim::GripperLinks links;
  links.tool_link = "tool";
  links.left_finger_joint = "slide_l";
  links.right_finger_joint = "slide_r";
  links.camera_link = "";
  return links;
}

// A 1 mm ball at (x, y, z) in the tool frame (the tool at the origin, unrotated).
bool ball_hits(double x, double y, double z) {
  GraspCollisionChecker c(cylinder_hand(), cylinder_hand_links());
  btSphereShape ball(0.001f);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(x, y, z);
  c.add_shape(1, "ball", ball, T);
  return c.check_pose(Eigen::Isometry3d::Identity(), 0.06).collides;
}

// With the fingers 60 mm open the left pad's axis stands at x = 40 mm: a ball on the axis
// hits it, one in the corner of the pad's bounding box (outside the round) does not.
TEST(GraspCollision, ACylinderPadCollidesAsACylinderNotItsBox) {
  EXPECT_TRUE(ball_hits(0.04, 0.0, -0.025));
  EXPECT_TRUE(ball_hits(0.04 + 0.0105, 0.0, -0.025));      // just inside the radius plus the ball's
  EXPECT_FALSE(ball_hits(0.04 + 0.0085, 0.0085, -0.025));  // 12 mm off the axis, in the box
  EXPECT_FALSE(ball_hits(0.04, 0.0, -0.052));              // below the pad's end
  const auto boxes =
      GraspCollisionChecker(cylinder_hand(), cylinder_hand_links()).gripper_boxes(0.06);
  ASSERT_EQ(boxes.size(), 2U);
  EXPECT_EQ(boxes[0].shape, ggtwin::sim::GripperBox::Shape::cylinder);
  EXPECT_NEAR(boxes[0].size_m.x(), 0.02, 1e-12);  // the bounding box, for drawing
  EXPECT_NEAR(boxes[0].size_m.z(), 0.05, 1e-12);
}

}  // namespace
