#include "ggtwin/dataset/rectangle_metric.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace ggtwin::dataset {
namespace {

constexpr double kPi = std::numbers::pi;

GraspRectangle rect(double u, double v, double angle, double opening, double jaw) {
  return {u, v, angle, opening, jaw};
}

TEST(RectangleIou, IdenticalRectanglesGiveOne) {
  const auto a = rect(50, 40, 0.7, 30, 10);
  EXPECT_NEAR(rectangle_iou(a, a), 1.0, 1e-12);
}

TEST(RectangleIou, ShiftedAxisAlignedSquaresHaveTheHandComputedOverlap) {
  // 10x10 squares offset by 5 px along u: intersection 50, union 150.
  EXPECT_NEAR(rectangle_iou(rect(0, 0, 0, 10, 10), rect(5, 0, 0, 10, 10)), 1.0 / 3.0, 1e-12);
  // Offset by (5, 5): intersection 25, union 175.
  EXPECT_NEAR(rectangle_iou(rect(0, 0, 0, 10, 10), rect(5, 5, 0, 10, 10)), 25.0 / 175.0, 1e-12);
  // Disjoint.
  EXPECT_EQ(rectangle_iou(rect(0, 0, 0, 10, 10), rect(30, 0, 0, 10, 10)), 0.0);
}

TEST(RectangleIou, CrossedRectanglesShareTheirCentralSquare) {
  // 40x10 and the same turned by 90 degrees: intersection 10x10, union 800 - 100.
  EXPECT_NEAR(rectangle_iou(rect(0, 0, 0, 40, 10), rect(0, 0, kPi / 2, 40, 10)), 100.0 / 700.0,
              1e-12);
  // A square turned by 45 degrees inside a square: regular octagon overlap.
  const double s = 10.0, octagon = 2.0 * s * s * (std::sqrt(2.0) - 1.0);
  EXPECT_NEAR(rectangle_iou(rect(0, 0, 0, s, s), rect(0, 0, kPi / 4, s, s)),
              octagon / (2 * s * s - octagon), 1e-9);
}

TEST(RectangleIou, NestedRectangleIsTheAreaRatio) {
  EXPECT_NEAR(rectangle_iou(rect(10, 10, 0.3, 40, 20), rect(10, 10, 0.3, 20, 10)), 0.25, 1e-12);
}

TEST(AngleDifference, WrapsAtPlusMinusNinetyDegrees) {
  EXPECT_NEAR(grasp_angle_difference(kPi / 2 - 0.1, -kPi / 2 + 0.1), 0.2, 1e-12);
  EXPECT_NEAR(grasp_angle_difference(0.2, 0.2 + kPi), 0.0, 1e-12);
  EXPECT_NEAR(grasp_angle_difference(0.0, kPi / 2), kPi / 2, 1e-12);
}

TEST(RectangleMatch, AngleWrapAtNinetyDegreesStillMatches) {
  // 85 and -85 degrees are 10 degrees apart: a match. 0 and 40 degrees are not.
  const auto truth = rect(100, 100, 85 * kPi / 180, 60, 20);
  EXPECT_TRUE(rectangle_matches(rect(100, 100, -85 * kPi / 180, 60, 30), {truth}));
  EXPECT_FALSE(
      rectangle_matches(rect(100, 100, 40 * kPi / 180, 60, 30), {rect(100, 100, 0.0, 60, 30)}));
  EXPECT_TRUE(
      rectangle_matches(rect(100, 100, 29 * kPi / 180, 60, 30), {rect(100, 100, 0.0, 60, 30)}));
}

TEST(RectangleMatch, IouMustExceedAQuarter) {
  // 10x10 squares offset by 6 along u: intersection 40, union 160 -> exactly 0.25: no.
  EXPECT_FALSE(rectangle_matches(rect(6, 0, 0, 10, 10), {rect(0, 0, 0, 10, 10)}));
  EXPECT_TRUE(rectangle_matches(rect(5.9, 0, 0, 10, 10), {rect(0, 0, 0, 10, 10)}));
  EXPECT_FALSE(rectangle_matches(rect(0, 0, 0, 10, 10), {}));
}

TEST(TopK, PerfectPredictionScoresOne) {
  const std::vector<GraspRectangle> truth{rect(80, 120, -0.4, 50, 25), rect(20, 30, 1.0, 30, 15)};
  int correct = 0;
  for (const auto& t : truth) {
    // A prediction with the label's own centre, angle and width (jaw = width / 2).
    correct += first_match_in_top_k({t.as_image_grasp()}, truth, 1) == 0 ? 1 : 0;
  }
  EXPECT_EQ(correct, 2);
}

TEST(TopK, LaterGraspCountsOnlyWithinK) {
  const std::vector<GraspRectangle> truth{rect(80, 120, 0.0, 40, 20)};
  const std::vector<ImageGrasp> ranked{rect(10, 10, 0, 40, 20).as_image_grasp(),
                                       truth[0].as_image_grasp()};
  EXPECT_EQ(first_match_in_top_k(ranked, truth, 1), -1);
  EXPECT_EQ(first_match_in_top_k(ranked, truth, 2), 1);
}

TEST(GraspRectangle, CornersRoundTripAndFollowTheImageGraspConvention) {
  const auto r = rect(30, 40, 0.5, 24, 8);
  const auto back = GraspRectangle::from_corners(r.corners());
  EXPECT_NEAR(back.u_px, 30, 1e-12);
  EXPECT_NEAR(back.v_px, 40, 1e-12);
  EXPECT_NEAR(back.angle_rad, 0.5, 1e-12);
  EXPECT_NEAR(back.opening_px, 24, 1e-12);
  EXPECT_NEAR(back.jaw_px, 8, 1e-12);
  // Positive angles point up-right in the image (v decreases along the opening edge).
  const auto c = r.corners();
  EXPECT_GT(c[1].x(), c[0].x());
  EXPECT_LT(c[1].y(), c[0].y());
}

}  // namespace
}  // namespace ggtwin::dataset
