// Whether the fingers reach their closing height beside the object, on analytic views
// from 350 mm straight down (analytic_top_view.h): a bar with a second one beside it (the
// cable's coil, the clamp's jaws), and balls narrower and wider than the 70 mm opening.
#include "ggtwin/grasp_clearance.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "analytic_top_view.h"

namespace ggtwin {
namespace {

using namespace analytic;  // NOLINT(google-build-using-namespace): the views

constexpr double kFloor_m = 0.004;  // the table plus 4 mm, as the detector sets it

// A grasp across the bar at its middle, 50 mm wide: the controllers open to 70 mm.
FingerClearance across_bar(const Scene& s) {
  const ImageGrasp g = at(Eigen::Vector3d(0, 0, 0.018), s.yaw_rad + M_PI / 2);
  return finger_clearance(g, world_of(s, g), s.lookup(), kPxPerM, kFloor_m, {});
}

// A second bar `gap_m` from the first's centre line along the closing axis.
Scene bar_with_neighbour(double gap_m) {
  Scene s;
  const double a = s.yaw_rad + M_PI / 2;
  s.neighbour_m = Eigen::Vector2d(gap_m * std::cos(a), gap_m * std::sin(a));
  return s;
}

TEST(FingerClearance, ClearsAGraspAcrossALoneBar) {
  const FingerClearance c = across_bar(Scene{});
  EXPECT_FALSE(c.collides);
  EXPECT_TRUE(std::isinf(c.excess_m)) << "only the table is under the fingers";
}

TEST(FingerClearance, FlagsAFingerComingDownOnABarBeside) {
  // 30 mm centre to centre: the neighbour spans 21-39 mm, the finger 35-47 mm. The tool
  // goes to 6 mm above the table, the tips to 1 mm; the bar stands 18 mm.
  for (const double gap_m : {0.03, -0.03}) {
    const FingerClearance c = across_bar(bar_with_neighbour(gap_m));
    EXPECT_TRUE(c.collides) << gap_m;
    EXPECT_NEAR(c.excess_m, 0.017, 0.001) << gap_m;
  }
}

TEST(FingerClearance, TakesTheImageAngleEitherWayRound) {
  // A camera turned about its axis maps the image's closing direction onto the world's
  // the other way round: the same grasp, half a turn apart in the image.
  const Scene s = bar_with_neighbour(0.03);
  ImageGrasp g = at(Eigen::Vector3d(0, 0, 0.018), s.yaw_rad + M_PI / 2);
  const WorldGrasp w = world_of(s, g);
  g.angle_rad -= M_PI;
  EXPECT_TRUE(finger_clearance(g, w, s.lookup(), kPxPerM, kFloor_m, {}).collides);
}

TEST(FingerClearance, ClearsABarBesideBeyondTheFinger) {
  // 65 mm: the neighbour starts 56 mm out, past the finger's 47 mm and the 3 mm slack.
  EXPECT_FALSE(across_bar(bar_with_neighbour(0.065)).collides);
  // Along the bar, not across it: the second bar lies end to end with the first.
  Scene s;
  s.neighbour_m = Eigen::Vector2d(0.13 * std::cos(s.yaw_rad), 0.13 * std::sin(s.yaw_rad));
  EXPECT_FALSE(across_bar(s).collides);
}

TEST(FingerClearance, LetsFingersStoppedHighStillGripATallPart) {
  // A 12 mm fin standing 40 mm with an 8 mm ledge beside it (a mug's handle over its
  // body): the fingers stop on the ledge, 7 mm above their 1 mm goal, with 32 mm of fin
  // between the pads above them.
  Scene s = bar_with_neighbour(0.03);
  s.half = Eigen::Vector3d(0.06, 0.006, 0.02);
  s.neighbour_half_m = Eigen::Vector3d(0.06, 0.009, 0.004);
  const ImageGrasp g = at(Eigen::Vector3d(0, 0, 0.04), s.yaw_rad + M_PI / 2);
  const WorldGrasp w = world_of(s, g);
  const FingerClearance strict = finger_clearance(g, w, s.lookup(), kPxPerM, kFloor_m, {});
  EXPECT_TRUE(strict.collides) << "by default any stop above the tips collides";
  EXPECT_NEAR(strict.excess_m, 0.007, 0.001);
  FingerClearanceOptions grip;
  grip.min_grip_m = 0.03;
  EXPECT_FALSE(finger_clearance(g, w, s.lookup(), kPxPerM, kFloor_m, grip).collides);
  grip.min_grip_m = 0.035;
  EXPECT_TRUE(finger_clearance(g, w, s.lookup(), kPxPerM, kFloor_m, grip).collides);
  // A finger on the bar beside, as high as the one grasped, leaves nothing to grip.
  const Scene twin_bars = bar_with_neighbour(0.03);
  const ImageGrasp h = at(Eigen::Vector3d(0, 0, 0.018), twin_bars.yaw_rad + M_PI / 2);
  grip.min_grip_m = 0.001;
  EXPECT_TRUE(
      finger_clearance(h, world_of(twin_bars, h), twin_bars.lookup(), kPxPerM, kFloor_m, grip)
          .collides);
}

TEST(FingerClearance, ReturnsOnAGraspWithoutDepth) {
  // The detector's pixels per metre come from the depth at the grasp: none there gives
  // infinity (the closed loop met one in a heap); the scan must not run for ever.
  const Scene s = bar_with_neighbour(0.03);
  const ImageGrasp g = at(Eigen::Vector3d(0, 0, 0.018), s.yaw_rad + M_PI / 2);
  for (const double px_per_m : {std::numeric_limits<double>::infinity(),
                                std::numeric_limits<double>::quiet_NaN(), 0.0, -1.0}) {
    const FingerClearance c =
        finger_clearance(g, world_of(s, g), s.lookup(), px_per_m, kFloor_m, {});
    EXPECT_FALSE(c.collides) << px_per_m;
  }
}

// A ball, grasped at its top across its middle, as wide as it is.
FingerClearance across_ball(double radius_m) {
  Scene s;
  s.kind = Scene::Kind::ball;
  s.radius_m = radius_m;
  const ImageGrasp g = at(Eigen::Vector3d(0, 0, 2 * radius_m), 0.0);
  WorldGrasp w = world_of(s, g);
  w.width_m = 2 * radius_m;
  return finger_clearance(g, w, s.lookup(), kPxPerM, kFloor_m, {});
}

TEST(FingerClearance, FlagsABallWiderThanTheOpening) {
  EXPECT_FALSE(across_ball(0.033).collides) << "66 mm in a 70 mm opening";
  const FingerClearance wide = across_ball(0.04);  // the household mug is 80 mm
  EXPECT_TRUE(wide.collides);
  // The ball's flank at 35 mm from its axis stands 59 mm; the tips go to 25 mm.
  EXPECT_NEAR(wide.excess_m, 0.04 + std::sqrt(0.04 * 0.04 - 0.035 * 0.035) - 0.025, 0.004);
}

TEST(FingerClearance, FollowsTheControllersDepthAndMargin) {
  // Tips held 20 mm above the bar beside (tool 39 mm up): it clears.
  FingerClearanceOptions high;
  high.min_tool_z_m = 0.039;
  const Scene s = bar_with_neighbour(0.03);
  const ImageGrasp g = at(Eigen::Vector3d(0, 0, 0.018), s.yaw_rad + M_PI / 2);
  EXPECT_FALSE(finger_clearance(g, world_of(s, g), s.lookup(), kPxPerM, kFloor_m, high).collides);
  // Opened only to 30 mm, the fingers stand 15-27 mm out, on the neighbour's near half.
  FingerClearanceOptions narrow;
  narrow.width_margin_m = 0.0;
  narrow.max_opening_m = 0.03;
  EXPECT_TRUE(finger_clearance(g, world_of(s, g), s.lookup(), kPxPerM, kFloor_m, narrow).collides);
  // And 65 mm out is clear at 70 mm but not at a 100 mm opening (fingers 50-62 mm).
  FingerClearanceOptions wide;
  wide.width_margin_m = 0.05;
  wide.max_opening_m = 0.1;
  const Scene far = bar_with_neighbour(0.065);
  EXPECT_TRUE(
      finger_clearance(g, world_of(far, g), far.lookup(), kPxPerM, kFloor_m, wide).collides);
}

}  // namespace
}  // namespace ggtwin
