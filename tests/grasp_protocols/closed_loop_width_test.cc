// The closed loop opens the fingers to the width predicted from frames taken more than
// width_freeze_depth_m (250 mm, as the reference controller) from the grasp; closer,
// the object fills the view and the network's pixel width stops scaling with it
// (measured in the twin: a 66 mm ball predicted 65-78 mm at 370 mm, 45-51 mm at 190 mm).
#include <gtest/gtest.h>

#include "closed_loop_test_support.h"

namespace {

using ggtwin::test::closed_loop;

// One detection: a grasp 0.1 m below the tool with `width_m`, seen from `depth_m`.
ggtwin::Detection detection(double width_m, double depth_m) {
  ggtwin::Detection d;
  ggtwin::ImageGrasp ig;
  ig.u_px = 320;
  ig.v_px = 240;
  ig.quality = 0.9;
  ig.width_px = 100;
  ggtwin::WorldGrasp wg;
  wg.position_m = Eigen::Vector3d(0.45, 0.0, 0.1);
  wg.width_m = width_m;
  wg.quality = 0.9;
  d.image_grasps = {ig};
  d.world_grasps = {wg};
  d.depth_m = {depth_m};
  return d;
}

// The finger rate commanded with the fingers open `open_m`: zero when the target
// opening (width + 20 mm margin) equals it.
double finger_rate(ggtwin::Controller& c, const ggtwin::Detection& d, double t_s) {
  const auto cmd = ggtwin::test::see(c, d, t_s);
  EXPECT_EQ(cmd.gripper, ggtwin::GripperCommandKind::velocity);
  return cmd.gripper_value;
}

TEST(ClosedLoopWidth, KeepsTheWidthSeenFromBeyondTheFreezeDepth) {
  auto c = closed_loop();
  EXPECT_NEAR(finger_rate(*c, detection(0.05, 0.30), 0.0), 0.0, 1e-9);
  // Closer than 250 mm: narrower predictions no longer move the fingers.
  EXPECT_NEAR(finger_rate(*c, detection(0.035, 0.22), 0.01), 0.0, 1e-9);
  EXPECT_NEAR(finger_rate(*c, detection(0.02, 0.21), 0.02), 0.0, 1e-9);
}

TEST(ClosedLoopWidth, FollowsEveryWidthWhenTheFreezeIsOff) {
  auto c = closed_loop("{width_freeze_depth_m: 0}");
  EXPECT_NEAR(finger_rate(*c, detection(0.05, 0.30), 0.0), 0.0, 1e-9);
  // Averaged over the last frames: (0.05 + 0.035) / 2 + 0.02 = 0.0625 m wanted.
  EXPECT_NEAR(finger_rate(*c, detection(0.035, 0.22), 0.01), 5.0 * (0.0625 - 0.07), 1e-9);
}

TEST(ClosedLoopWidth, UsesTheFirstWidthWhenNoFrameWasFarEnough) {
  auto c = closed_loop();
  EXPECT_NEAR(finger_rate(*c, detection(0.04, 0.22), 0.0), 5.0 * (0.06 - 0.07), 1e-9);
  EXPECT_NEAR(finger_rate(*c, detection(0.02, 0.21), 0.01), 5.0 * (0.06 - 0.07), 1e-9);
}

}  // namespace
