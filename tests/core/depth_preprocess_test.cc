#include "ggtwin/depth_preprocess.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "ggtwin/camera_intrinsics.h"
#include "ggtwin/error.h"
#include "ggtwin/grasp_transforms.h"

namespace ggtwin {
namespace {

DepthImage plane(int w, int h, float d) { return DepthImage(w, h, d); }

TEST(DepthPreprocess, CentredCropOfTheRobotsFrame) {
  const CropWindow w = centred_crop(plane(640, 480, 0.5f), 400);
  EXPECT_EQ(w.size, 400);
  EXPECT_EQ(w.row0, 40);
  EXPECT_EQ(w.col0, 120);
  EXPECT_EQ(centred_crop(plane(640, 480, 0.5f), 10000).size, 480);  // clamped to the short side
}

TEST(DepthPreprocess, NetworkPixelMapsBackToInputPixelAndTo3D) {
  // Crop/resize/back-projection round trip: a point in front of the camera, projected
  // into the 640x480 frame, found in the 300 px map, mapped back, deprojected.
  const CameraIntrinsics K = sr300_intrinsics();
  const CropWindow w = centred_crop(plane(640, 480, 0.5f), 400);
  const Eigen::Vector3d p_camera(0.031, -0.022, 0.47);
  const Eigen::Vector2d uv = K.project(p_camera);
  const double col = w.output_col(uv.x()), row = w.output_row(uv.y());
  EXPECT_GT(col, 0);
  EXPECT_LT(col, 300);
  const Eigen::Vector3d back = K.deproject(w.input_u(col), w.input_v(row), p_camera.z());
  EXPECT_TRUE(back.isApprox(p_camera, 1e-12)) << back.transpose();
  // Pixel centres align: network pixel 0 covers input pixels [col0, col0 + 4/3).
  EXPECT_NEAR(w.input_u(0), 120 + 0.5 * 400.0 / 300.0 - 0.5, 1e-12);
}

TEST(DepthPreprocess, InpaintsHolesAndNormalisesLikeTheDetector) {
  DepthImage img = plane(640, 480, 0.6f);
  for (int r = 200; r < 230; ++r)
    for (int c = 300; c < 330; ++c) img.at(r, c) = std::numeric_limits<float>::quiet_NaN();
  img.at(100, 100) = 0.0f;  // zero is invalid too
  const PreparedDepth p = prepare_depth(img, centred_crop(img, 400));
  ASSERT_EQ(p.depth_m.size(), 300u * 300u);
  EXPECT_GT(p.invalid_fraction, 0.0);
  for (float d : p.depth_m) ASSERT_NEAR(d, 0.6f, 1e-4f);  // holes filled from a flat plane
  EXPECT_NEAR(p.mean_depth_m, 0.6, 1e-4);
  for (float v : p.network_in) ASSERT_NEAR(v, 0.0f, 1e-4f);
}

TEST(DepthPreprocess, ClipsToPlusMinusOneMetre) {
  DepthImage img = plane(300, 300, 0.5f);
  img.at(150, 150) = 5.0f;
  const PreparedDepth p = prepare_depth(img, centred_crop(img, 300));
  EXPECT_FLOAT_EQ(p.network_in[150 * 300 + 150], 1.0f);
}

TEST(DepthPreprocess, AllInvalidOrEmptyIsAnInputError) {
  EXPECT_THROW(prepare_depth(plane(640, 480, std::numeric_limits<float>::quiet_NaN()),
                             centred_crop(plane(640, 480, 1.0f), 400)),
               InputError);
  EXPECT_THROW(prepare_depth(plane(640, 480, 0.0f), centred_crop(plane(640, 480, 1.0f), 400)),
               InputError);
  EXPECT_THROW(centred_crop(DepthImage(), 400), InputError);
  EXPECT_THROW(centred_crop(plane(3, 3, 0.5f), 400), InputError);
  EXPECT_THROW(centred_crop(plane(640, 31, 0.5f), 400), InputError);
  EXPECT_EQ(centred_crop(plane(32, 32, 0.5f), 400).size, 32);
}

}  // namespace
}  // namespace ggtwin
