// The free-floating KG-2 trial on a 40 mm box: centred between the fingers it is held
// after the lift and shake; 60 mm beside it the fingers close on nothing. The household
// marker, closed across it along its length, is held with the pads' torsional friction
// and mostly dropped without it.
#include "ggtwin/sim/datagen/grasp_trial.h"

#include <gtest/gtest.h>

#include <cstdio>

#include "ggtwin/sim/datagen/datagen_scene.h"
#include "ggtwin/sim/datagen/grasp_candidates.h"
#include "ggtwin/sim/datagen/image_generator.h"
#include "ggtwin/sim/object_manifest.h"
#include "test_box.h"

namespace ggtwin::sim::datagen {
namespace {

const RobotModel& mico() {
  static const RobotModel m = RobotModel::from_urdf_file(default_robot_urdf());
  return m;
}

Scene box_scene() {
  ObjectSpec box = ggtwin::test::box(Eigen::Vector3d::Constant(0.04));
  box.name = "box40";
  Scene s;
  s.objects.push_back(box);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(0.45, 0.0, 0.02);
  s.T_base_objects.push_back(T);
  return s;
}

TrialResult try_box(double offset_x_m, double phi_rad) {
  const auto world = build_scene_world(box_scene(), {});
  world->settle(0.5);
  const GraspCollisionChecker checker(mico());
  const double opening_m = 0.06;
  return run_grasp_trial(*world, checker.gripper_boxes(opening_m),
                         vertical_tool_pose({0.45 + offset_x_m, 0.0, 0.02}, phi_rad), opening_m);
}

TEST(GraspTrial, BoxCentredBetweenTheFingersIsHeld) {
  for (double phi : {0.0, 0.7, -1.2}) {
    const TrialResult r = try_box(0.0, phi);
    EXPECT_TRUE(r.success) << "phi " << phi << ": " << r.outcome;
    EXPECT_EQ(r.outcome, "held");
    EXPECT_EQ(r.object_name, "box40");
  }
}

TEST(GraspTrial, FingersBesideTheBoxCloseOnNothing) {
  const TrialResult r = try_box(0.09, M_PI / 2);
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.outcome, "no contact");
}

// The marker lies across the closing direction; grasped at 9 places 10 mm apart along
// its axis around the centre of mass.
int marker_holds(const TrialOptions& options) {
  const ObjectSpec marker =
      load_object_manifest(default_objects_dir() / "household.yaml").get("marker");
  const GraspCollisionChecker checker(mico());
  int held = 0;
  for (int i = -4; i <= 4; ++i) {
    Scene s;
    s.objects.push_back(marker);
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    T.translation() = Eigen::Vector3d(0.45, -0.01 * i, 0.03);
    s.T_base_objects.push_back(T);
    const auto world = build_scene_world(s, {});
    world->settle(1.0);
    held += run_grasp_trial(*world, checker.gripper_boxes(0.07),
                            vertical_tool_pose({0.45, 0.0, 0.0095}, 0.0), 0.07, options)
                .success;
  }
  return held;
}

TEST(GraspTrial, PadTorsionalFrictionHoldsTheMarker) {
  const int with_pads = marker_holds(TrialOptions{});
  TrialOptions point_contacts;
  point_contacts.finger_spinning_friction_m = 0.0;
  const int without = marker_holds(point_contacts);
  std::printf("marker held in %d of 9 grasps, %d without torsional friction\n", with_pads, without);
  // With the world's solver converged (200 iterations) point contacts hold the marker
  // near its middle too; the pads' torsional friction is what holds it off-centre.
  EXPECT_GE(with_pads, 8);
  EXPECT_LE(without, with_pads - 3);
}

}  // namespace
}  // namespace ggtwin::sim::datagen
