// Which of the detector's maxima the closed loop follows (paper Sec. V-E2: the one
// nearest the previous choice), given what the detector's checks found of them: a
// flagged grasp is followed only while none of the others fits.
#include <gtest/gtest.h>

#include <utility>
#include <vector>

#include "closed_loop_test_support.h"

namespace {

using ggtwin::GraspVerdict;
using ggtwin::test::closed_loop;

struct Candidate {
  double u_px;
  GraspVerdict verdict;
};

// A detection of grasps 0.1 m below the tool, seen from 300 mm, at pixel columns u.
ggtwin::Detection detection(const std::vector<Candidate>& candidates, bool with_checks = true) {
  ggtwin::Detection d;
  for (const Candidate& c : candidates) {
    ggtwin::ImageGrasp ig;
    ig.u_px = c.u_px;
    ig.v_px = 240;
    ig.quality = 0.9;
    ig.width_px = 100;
    ggtwin::WorldGrasp wg;
    wg.position_m = Eigen::Vector3d(0.45 + 0.0005 * (c.u_px - 320), 0.0, 0.1);
    wg.width_m = 0.04;
    wg.quality = 0.9;
    d.image_grasps.push_back(ig);
    d.world_grasps.push_back(wg);
    d.depth_m.push_back(0.3);
    if (with_checks) d.checks.push_back({c.verdict});
  }
  return d;
}

// The pixel column of the grasp the controller goes for after seeing `d` at `t_s`.
double followed_u(ggtwin::Controller& c, const ggtwin::Detection& d, double t_s) {
  const auto cmd = ggtwin::test::see(c, d, t_s);
  EXPECT_TRUE(cmd.target_px.has_value());
  return cmd.target_px ? cmd.target_px->u_px : -1.0;
}

TEST(ClosedLoopChoice, LeavesAFlaggedNeighbourForAGraspThatFits) {
  auto c = closed_loop();
  EXPECT_EQ(followed_u(*c, detection({{320, GraspVerdict::fits}}), 0.0), 320);
  // The nearest to the last choice lands a finger on the object; one further off fits.
  EXPECT_EQ(followed_u(*c,
                       detection({{400, GraspVerdict::fits},
                                  {322, GraspVerdict::finger_blocked},
                                  {330, GraspVerdict::too_wide}}),
                       0.01),
            400);
}

TEST(ClosedLoopChoice, FollowsTheNearestFlaggedGraspWhenNoneFits) {
  auto c = closed_loop();
  EXPECT_EQ(followed_u(*c, detection({{320, GraspVerdict::fits}}), 0.0), 320);
  EXPECT_EQ(followed_u(*c,
                       detection({{500, GraspVerdict::on_table},
                                  {330, GraspVerdict::too_wide},
                                  {322, GraspVerdict::finger_blocked}}),
                       0.01),
            322);
}

TEST(ClosedLoopChoice, FollowsTheNearestWhereTheDetectorChecksNothing) {
  auto c = closed_loop();
  EXPECT_EQ(followed_u(*c, detection({{320, GraspVerdict::fits}}, false), 0.0), 320);
  EXPECT_EQ(
      followed_u(*c, detection({{400, GraspVerdict::fits}, {322, GraspVerdict::unchecked}}, false),
                 0.01),
      322);
  // Unchecked counts as fitting where the detector does check.
  EXPECT_EQ(
      followed_u(*c, detection({{400, GraspVerdict::fits}, {324, GraspVerdict::unchecked}}), 0.02),
      324);
}

}  // namespace
