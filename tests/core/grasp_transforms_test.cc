#include "ggtwin/grasp_transforms.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace ggtwin {
namespace {

CameraIntrinsics sr300() {
  CameraIntrinsics K;
  K.fx = K.fy = 472.95;
  K.cx = 310.21;
  K.cy = 245.26;
  K.width = 640;
  K.height = 480;
  return K;
}

// Camera 0.4 m above the table looking straight down, image x along base x.
Eigen::Isometry3d looking_down(double height_m) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitX()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(0.1, -0.2, height_m);
  return T;
}

TEST(WrapGraspAngle, MapsIntoHalfOpenRangeModuloPi) {
  const double pi = std::numbers::pi;
  EXPECT_NEAR(wrap_grasp_angle(0.3), 0.3, 1e-12);
  EXPECT_NEAR(wrap_grasp_angle(0.3 + pi), 0.3, 1e-12);
  EXPECT_NEAR(wrap_grasp_angle(0.3 - 3 * pi), 0.3, 1e-12);
  EXPECT_NEAR(wrap_grasp_angle(pi / 2), -pi / 2, 1e-12);
  EXPECT_NEAR(wrap_grasp_angle(-pi / 2), -pi / 2, 1e-12);
}

TEST(ImageToCamera, PrincipalPointLiesOnOpticalAxisAndWidthScalesWithDepth) {
  const CameraIntrinsics K = sr300();
  ImageGrasp g{K.cx, K.cy, 0.0, 47.295, 0.9};
  const CameraGrasp c = image_to_camera(g, 0.5, K);
  EXPECT_NEAR(c.position_m.x(), 0.0, 1e-12);
  EXPECT_NEAR(c.position_m.y(), 0.0, 1e-12);
  EXPECT_NEAR(c.position_m.z(), 0.5, 1e-12);
  EXPECT_NEAR(c.width_m, 0.05, 1e-9);  // 47.295 px at 0.5 m with fx 472.95
  EXPECT_DOUBLE_EQ(c.quality, 0.9);
}

TEST(ImageToWorld, CounterClockwiseImageAngleMapsThroughADownwardCamera) {
  // Looking down (rotated pi about x): image u -> base +x, image v -> base -y.
  // An image angle of +30 deg (counter-clockwise as seen) points to (+u, -v), which
  // is (+x, +y) in the base frame: +30 deg about base z.
  const WorldGrasp w = image_to_world({200, 300, 30 * std::numbers::pi / 180, 20, 1}, 0.4, sr300(),
                                      looking_down(0.4));
  EXPECT_NEAR(w.angle_rad, 30 * std::numbers::pi / 180, 1e-9);
  EXPECT_NEAR(w.position_m.z(), 0.0, 1e-9);  // on the table
}

TEST(GraspRoundTrip, ImageToWorldToImageIsIdentityForTiltedCamera) {
  const CameraIntrinsics K = sr300();
  Eigen::Isometry3d T = looking_down(0.45);
  T.linear() = T.linear() *
               Eigen::AngleAxisd(14.0 * std::numbers::pi / 180, Eigen::Vector3d::UnitX())
                   .toRotationMatrix() *
               Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  for (double angle : {-1.5, -0.7, 0.0, 0.2, 1.1, 1.5}) {
    const ImageGrasp g{123.4, 321.0, angle, 37.5, 0.7};
    const double depth = 0.41;
    const WorldGrasp w = image_to_world(g, depth, K, T);
    const ImageGrasp back = world_to_image(w, K, T);
    EXPECT_NEAR(back.u_px, g.u_px, 1e-9);
    EXPECT_NEAR(back.v_px, g.v_px, 1e-9);
    EXPECT_NEAR(wrap_grasp_angle(back.angle_rad - g.angle_rad), 0.0, 1e-9) << "angle " << angle;
    EXPECT_NEAR(back.width_px, g.width_px, 1e-9);
    EXPECT_DOUBLE_EQ(back.quality, g.quality);
  }
}

TEST(GraspRoundTrip, WorldToImageToWorldIsIdentity) {
  const CameraIntrinsics K = sr300();
  const Eigen::Isometry3d T = looking_down(0.4);
  const WorldGrasp w{Eigen::Vector3d(0.13, -0.18, 0.02), -0.6, 0.045, 0.8};
  const CameraGrasp c = world_to_camera(w, T);
  const ImageGrasp g = camera_to_image(c, K);
  const WorldGrasp back = image_to_world(g, c.position_m.z(), K, T);
  EXPECT_TRUE(back.position_m.isApprox(w.position_m, 1e-12));
  EXPECT_NEAR(back.angle_rad, w.angle_rad, 1e-12);
  EXPECT_NEAR(back.width_m, w.width_m, 1e-12);
}

}  // namespace
}  // namespace ggtwin

#include "ggtwin/transforms.h"

namespace ggtwin {
namespace {

TEST(PoseFromXyzRpy, FollowsTheUrdfFixedAxisConvention) {
  const Eigen::Isometry3d T = pose_from_xyz_rpy({1, 2, 3}, {0.1, -0.2, 0.3});
  const Eigen::Matrix3d want = (Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()) *
                                Eigen::AngleAxisd(-0.2, Eigen::Vector3d::UnitY()) *
                                Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitX()))
                                   .toRotationMatrix();
  EXPECT_TRUE(T.linear().isApprox(want, 1e-12));
  EXPECT_EQ(T.translation(), Eigen::Vector3d(1, 2, 3));
  // Roll alone turns y into z.
  EXPECT_TRUE((pose_from_xyz_rpy({0, 0, 0}, {M_PI / 2, 0, 0}).linear() * Eigen::Vector3d::UnitY())
                  .isApprox(Eigen::Vector3d::UnitZ(), 1e-12));
}

}  // namespace
}  // namespace ggtwin
