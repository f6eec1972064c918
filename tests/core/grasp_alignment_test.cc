// Turning a grasp across the narrowest part of the object and moving it off an object's
// tip, on analytic views from 350 mm straight down: an 18 mm bar (the household marker's
// size) lying at 30 degrees, a 66 mm ball, a 25 mm cube, the table at z = 0.
#include "ggtwin/grasp_alignment.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <optional>

#include "analytic_top_view.h"

namespace ggtwin {
namespace {

using namespace analytic;  // NOLINT(google-build-using-namespace): the views

// The band the centring walks find between the pads, over what stands 4 mm above the table.
double band_extent(const Scene& s, ImageGrasp g, double angle_rad) {
  g.angle_rad = angle_rad;
  CentringOptions o;
  o.min_floor_z_m = 0.004;
  return centre_grasp_on_depth(g, world_of(s, g), s.lookup(), kPxPerM, o).extent_m;
}

double angle_off_perpendicular_deg(double closing_rad, double bar_yaw_rad) {
  const double d = std::remainder(closing_rad - (bar_yaw_rad + M_PI / 2), M_PI);
  return std::abs(d) * 180.0 / M_PI;
}

TEST(TableHeight, IsTheMedianSurfaceWithAnObjectInView) {
  Scene s;
  const std::optional<double> z = table_height_m(s.lookup(), kGrid);
  ASSERT_TRUE(z.has_value());
  EXPECT_NEAR(*z, 0.0, 1e-6);
  EXPECT_FALSE(table_height_m([](int, int) { return std::optional<Eigen::Vector3d>(); }, kGrid));
}

TEST(NarrowestClosingAngle, TurnsAGraspFortyDegreesOffAcrossTheBar) {
  Scene s;
  const Eigen::Vector3d centre(0.0, 0.0, 0.018);
  for (double off_deg : {-40.0, -25.0, 25.0, 40.0}) {
    const double a0 = s.yaw_rad + M_PI / 2 + off_deg * M_PI / 180.0;
    const ImageGrasp g = at(centre, a0);
    const double a = narrowest_closing_angle(
        a0, [&](double angle) { return band_extent(s, g, angle); }, AlignmentOptions{});
    EXPECT_LE(angle_off_perpendicular_deg(a, s.yaw_rad), 7.6) << off_deg;
    EXPECT_GT(angle_off_perpendicular_deg(a0, s.yaw_rad), 24.0);
  }
}

// The bar's perpendicular at 1.9 rad is -1.24 in the network's [-pi/2, pi/2); a turn
// from 1.4 that crosses pi/2 comes back in that range.
TEST(NarrowestClosingAngle, TurnsIntoTheNetworksAngleRange) {
  Scene s;
  s.yaw_rad = 1.9 - M_PI / 2;
  const ImageGrasp g = at({0.0, 0.0, 0.018}, 1.4);
  const double a =
      narrowest_closing_angle(1.4, [&](double angle) { return band_extent(s, g, angle); }, {});
  EXPECT_GE(a, -M_PI / 2);
  EXPECT_LT(a, M_PI / 2);
  EXPECT_LE(angle_off_perpendicular_deg(a, s.yaw_rad), 7.6);
}

TEST(NarrowestClosingAngle, KeepsAGraspAlreadyAcrossTheBar) {
  Scene s;
  const double a0 = s.yaw_rad + M_PI / 2 + 3.0 * M_PI / 180.0;
  const ImageGrasp g = at({0.01, 0.0, 0.018}, a0);
  EXPECT_EQ(narrowest_closing_angle(a0, [&](double a) { return band_extent(s, g, a); }, {}), a0);
}

// Off the ball's middle some bands are a few millimetres narrower than the network's;
// turning to them would pinch the ball off its middle, and the fraction rule keeps it.
TEST(NarrowestClosingAngle, KeepsTheNetworksAngleOnABallOffItsMiddle) {
  Scene s;
  s.kind = Scene::Kind::ball;
  int tempted = 0;
  for (double off_m : {0.01, 0.02, 0.025})
    for (double a0 : {0.0, 0.4, 0.8, 1.2}) {
      const ImageGrasp g = at({0.0, off_m, 0.06}, a0);
      const auto extent = [&](double a) { return band_extent(s, g, a); };
      EXPECT_EQ(narrowest_closing_angle(a0, extent, {}), a0) << off_m << " " << a0;
      AlignmentOptions absolute_only;
      absolute_only.min_gain_fraction = 0.0;
      tempted += narrowest_closing_angle(a0, extent, absolute_only) != a0;
    }
  EXPECT_GT(tempted, 0);  // the 3 mm rule alone would have turned some
}

TEST(NarrowestClosingAngle, NeedsBothGainsToTurn) {
  const auto extent = [](double a) { return a == 0.0 ? 0.030 : 0.026; };  // 4 mm, 13 %
  AlignmentOptions o;
  EXPECT_EQ(narrowest_closing_angle(0.0, extent, o), 0.0);
  o.min_gain_fraction = 0.1;
  EXPECT_NE(narrowest_closing_angle(0.0, extent, o), 0.0);
  o.min_gain_m = 0.005;
  EXPECT_EQ(narrowest_closing_angle(0.0, extent, o), 0.0);
}

// Along the bar from its middle: the grasp closes across the bar.
ImageGrasp across_bar_at(const Scene& s, double along_m) {
  const Eigen::Vector3d p(along_m * std::cos(s.yaw_rad), along_m * std::sin(s.yaw_rad), 0.018);
  return at(p, s.yaw_rad + M_PI / 2);
}

double along_bar(const Scene& s, const Eigen::Vector3d& p) {
  return p.x() * std::cos(s.yaw_rad) + p.y() * std::sin(s.yaw_rad);
}

TEST(ShiftOffTip, MovesAGraspAtTheBarsEndInwardUntilThePadsAreOnIt) {
  Scene s;
  const TipShiftOptions o;
  const double need = 0.5 * o.jaw_m + o.margin_m;  // 17 mm
  for (double sign : {-1.0, 1.0}) {
    const ImageGrasp g = across_bar_at(s, sign * 0.055);  // 5 mm from the end
    const ShiftedGrasp out = shift_grasp_off_tip(g, world_of(s, g), s.lookup(), kPxPerM, 0.004, o);
    const double along = along_bar(s, out.world.position_m);
    EXPECT_NEAR(std::abs(along), 0.06 - need, 0.003) << sign;
    EXPECT_LT(along * sign, 0.055);
    EXPECT_NEAR(out.world.position_m.z(), 0.018, 0.001);
    // The image pixel is the one looking at the new centre.
    const std::optional<Eigen::Vector3d> seen =
        s.hit(static_cast<int>(out.image.u_px), static_cast<int>(out.image.v_px));
    ASSERT_TRUE(seen.has_value());
    EXPECT_NEAR(along_bar(s, *seen), along, 0.002);
  }
}

TEST(ShiftOffTip, LeavesAGraspWithThePadsOnTheBar) {
  Scene s;
  for (double along : {0.0, 0.03, -0.035}) {
    const ImageGrasp g = across_bar_at(s, along);
    const ShiftedGrasp out = shift_grasp_off_tip(g, world_of(s, g), s.lookup(), kPxPerM, 0.004, {});
    EXPECT_EQ(out.shift_m, 0.0) << along;
    EXPECT_EQ(out.image.u_px, g.u_px);
    EXPECT_EQ(out.image.v_px, g.v_px);
  }
}

TEST(ShiftOffTip, CentresThePadsOnAnObjectShorterThanThem) {
  Scene s;
  s.kind = Scene::Kind::cube;
  s.yaw_rad = 0.0;
  // Closing along x, the pads along y, 7 mm off the cube's middle.
  const ImageGrasp g = at({0.0, 0.007, 0.025}, 0.0);
  const ShiftedGrasp out = shift_grasp_off_tip(g, world_of(s, g), s.lookup(), kPxPerM, 0.004, {});
  EXPECT_NEAR(out.world.position_m.y(), 0.0, 0.0015);
  EXPECT_NEAR(out.world.position_m.x(), 0.0, 0.001);  // moved along the pads only
}

// With the table counted as object (no floor above it), no tip is found.
TEST(ShiftOffTip, NeedsAFloorAboveTheTable) {
  Scene s;
  const ImageGrasp g = across_bar_at(s, 0.055);
  const double no_floor = -std::numeric_limits<double>::infinity();
  EXPECT_EQ(shift_grasp_off_tip(g, world_of(s, g), s.lookup(), kPxPerM, no_floor, {}).shift_m, 0.0);
}

}  // namespace
}  // namespace ggtwin
