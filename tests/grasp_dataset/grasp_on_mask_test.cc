// The rule real frames are scored with: a grasp is on the object when its centre is
// within the tolerance of the mask; the object's extent across the fingers is the mask's
// run along the closing axis at the run's depth.
#include "ggtwin/grasp_on_mask.h"

#include <gtest/gtest.h>

#include <cmath>

namespace ggtwin {
namespace {

// A 100 x 80 frame at 0.5 m with a filled rectangle [c0, c1] x [r0, r1] as the object.
struct TinyFrame {
  DepthImage depth{100, 80, 0.5f};
  CameraIntrinsics K;
  dataset::BinaryMask mask{100, 80};
  TinyFrame(int c0, int c1, int r0, int r1) {
    K.fx = K.fy = 500.0;
    K.cx = 50.0;
    K.cy = 40.0;
    K.width = 100;
    K.height = 80;
    for (int r = r0; r <= r1; ++r)
      for (int c = c0; c <= c1; ++c) mask.set(r, c);
  }
};

ImageGrasp grasp_at(double u, double v, double angle_rad = 0.0) {
  ImageGrasp g;
  g.u_px = u;
  g.v_px = v;
  g.angle_rad = angle_rad;
  g.width_px = 30;
  return g;
}

TEST(GraspOnMask, DistanceIsZeroOnTheMaskAndEuclideanOffIt) {
  const TinyFrame f(40, 59, 30, 49);
  EXPECT_EQ(distance_to_mask_px(f.mask, 45, 35), 0.0);
  EXPECT_DOUBLE_EQ(distance_to_mask_px(f.mask, 64, 40), 5.0);  // 5 px right of column 59
  EXPECT_DOUBLE_EQ(distance_to_mask_px(f.mask, 62, 52), std::hypot(3.0, 3.0));  // off a corner
  EXPECT_TRUE(std::isinf(distance_to_mask_px(dataset::BinaryMask(10, 10), 5, 5)));
}

TEST(GraspOnMask, OnTheObjectWithinTheToleranceOnly) {
  const TinyFrame f(40, 59, 30, 49);
  GraspOnMaskOptions o;
  o.tolerance_px = 5.0;
  EXPECT_TRUE(score_grasp_on_mask(f.depth, f.K, f.mask, grasp_at(50, 40), o).on_object);
  EXPECT_TRUE(score_grasp_on_mask(f.depth, f.K, f.mask, grasp_at(64, 40), o).on_object);
  EXPECT_FALSE(score_grasp_on_mask(f.depth, f.K, f.mask, grasp_at(65, 40), o).on_object);
  o.tolerance_px = 0.0;
  EXPECT_FALSE(score_grasp_on_mask(f.depth, f.K, f.mask, grasp_at(60, 40), o).on_object);
}

TEST(GraspOnMask, ExtentIsTheMaskRunAlongTheClosingAxisInMetres) {
  // 20 px wide, 10 px tall at 0.5 m and fx 500: 20 mm across, 10 mm along v.
  const TinyFrame f(40, 59, 35, 44);
  EXPECT_NEAR(object_extent_across_m(f.depth, f.K, f.mask, grasp_at(50, 40, 0.0), 5), 0.020,
              0.0011);
  EXPECT_NEAR(object_extent_across_m(f.depth, f.K, f.mask, grasp_at(50, 40, M_PI / 2), 5), 0.010,
              0.0011);
  // Diagonally across the 10 px band: 10 / sin 45 deg.
  EXPECT_NEAR(object_extent_across_m(f.depth, f.K, f.mask, grasp_at(50, 40, M_PI / 4), 5),
              0.010 * std::sqrt(2.0), 0.0015);
  // Just off the mask: measured through the nearest mask pixel.
  EXPECT_NEAR(object_extent_across_m(f.depth, f.K, f.mask, grasp_at(50, 47, 0.0), 5), 0.020,
              0.0011);
  // Too far off: not measured.
  EXPECT_TRUE(std::isnan(object_extent_across_m(f.depth, f.K, f.mask, grasp_at(50, 60, 0.0), 5)));
}

TEST(GraspOnMask, ExtentScalesWithDepthAndSkipsInvalidPixels) {
  TinyFrame f(40, 59, 35, 44);
  for (float& z : f.depth.depth_m) z = 1.0f;
  for (int c = 40; c < 50; ++c) f.depth.at(40, c) = std::nanf("");  // a hole on the run
  EXPECT_NEAR(object_extent_across_m(f.depth, f.K, f.mask, grasp_at(50, 40, 0.0), 5), 0.040,
              0.0021);
  for (int c = 40; c <= 59; ++c) f.depth.at(40, c) = std::nanf("");
  EXPECT_TRUE(std::isnan(object_extent_across_m(f.depth, f.K, f.mask, grasp_at(50, 40, 0.0), 5)));
  EXPECT_FALSE(score_grasp_on_mask(f.depth, f.K, f.mask, grasp_at(50, 40, 0.0)).fits);
}

TEST(GraspOnMask, FitsWhenTheExtentIsWithinTheOpening) {
  const TinyFrame f(20, 79, 35, 44);  // 60 px = 60 mm across, 10 mm along v
  GraspOnMaskOptions o;
  o.opening_m = 0.07;
  EXPECT_TRUE(score_grasp_on_mask(f.depth, f.K, f.mask, grasp_at(50, 40, 0.0), o).fits);
  o.opening_m = 0.05;
  EXPECT_FALSE(score_grasp_on_mask(f.depth, f.K, f.mask, grasp_at(50, 40, 0.0), o).fits);
  EXPECT_TRUE(score_grasp_on_mask(f.depth, f.K, f.mask, grasp_at(50, 40, M_PI / 2), o).fits);
  // A miss never fits.
  EXPECT_FALSE(score_grasp_on_mask(f.depth, f.K, f.mask, grasp_at(5, 5, 0.0), o).fits);
}

}  // namespace
}  // namespace ggtwin
