// The GG-CNN detector plugin in the test's own process, with the shipped model, on an
// analytic top view of a bar: the glue between frames, the network and the grasp
// post-processing, without the app (so the sanitizer builds run it too).
#include <gtest/gtest.h>

#include <cmath>

#include "analytic_top_view.h"
#include "ggtwin/grasp_detector.h"
#include "support/plugin_under_test.h"

namespace ggtwin {
namespace {

DepthFrame bar_frame(const analytic::Scene& scene) {
  DepthFrame f;
  f.image = DepthImage(analytic::kGrid, analytic::kGrid);
  for (int r = 0; r < analytic::kGrid; ++r) {
    for (int c = 0; c < analytic::kGrid; ++c) {
      const Eigen::Vector3d p = *scene.hit(c, r);
      f.image.at(r, c) = static_cast<float>(analytic::kHeight - p.z());  // depth along the axis
    }
  }
  f.intrinsics.fx = f.intrinsics.fy = analytic::kF;
  f.intrinsics.cx = f.intrinsics.cy = analytic::kC;
  f.intrinsics.width = f.intrinsics.height = analytic::kGrid;
  // Camera axes in the base frame: x along x, y (image down) along -y, z (view) along -z.
  f.T_base_camera.linear() = Eigen::Vector3d(1, -1, -1).asDiagonal();
  f.T_base_camera.translation() = Eigen::Vector3d(0, 0, analytic::kHeight);
  return f;
}

TEST(GgcnnDetectorPlugin, PutsItsBestGraspOnTheBar) {
  test::PluginUnderTest det("ggcnn", PluginKind::detector);
  det.configure("{}");
  det.managed->activate();
  const analytic::Scene scene;  // an 18 mm bar, 120 mm long, at 30 degrees
  const Detection d = det.as<GraspDetector>().detect(bar_frame(scene));
  ASSERT_FALSE(d.world_grasps.empty());
  const WorldGrasp& best = d.world_grasps.front();
  // In the bar's own frame: along it within its half-length, across it within its width.
  const Eigen::Vector2d axis(std::cos(scene.yaw_rad), std::sin(scene.yaw_rad));
  const Eigen::Vector2d p = best.position_m.head<2>();
  EXPECT_LE(std::abs(p.dot(axis)), scene.half.x()) << best.position_m.transpose();
  EXPECT_LE(std::abs(p.dot(Eigen::Vector2d(-axis.y(), axis.x()))), scene.half.y() + 0.005)
      << best.position_m.transpose();
  EXPECT_NEAR(best.position_m.z(), 2 * scene.half.z(), 0.01);
}

}  // namespace
}  // namespace ggtwin
