// The shipped model (plugins/ggcnn/models/ggcnn_twin.ggcnn) is `ggtwin detect`'s
// default: on a box rendered by the twin's own camera model it must put its best grasp
// on the box, and one of its three best across the box's short side (the model's angles
// are its weak point: README "The shipped model"). Needs no shared data.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "cli_process.h"
#include "ggtwin/npy.h"
#include "ggtwin/sim/bullet_world.h"
#include "ggtwin/sim/render_depth.h"
#include "ggtwin/sim/render_mesh.h"
#include "ggtwin/sim/sr300_model.h"
#include "test_box.h"

namespace ggtwin {
namespace {

const std::filesystem::path kShippedModel = std::filesystem::path(GGTWIN_TEST_SOURCE_DIR) / ".." /
                                            "plugins" / "ggcnn" / "models" / "ggcnn_twin.ggcnn";

// Angle difference modulo pi, in [0, pi/2].
double grasp_angle_gap(double a, double b) {
  const double d = std::fmod(std::abs(a - b), M_PI);
  return std::min(d, M_PI - d);
}

TEST(ShippedModel, FindsAGraspOnARenderedBoxAndOneOfThreeAcrossIt) {
  ASSERT_TRUE(std::filesystem::exists(kShippedModel)) << kShippedModel;
  constexpr double kYaw = 1.1;  // rad, the box's long side in the base frame (63 deg in the image)
  const Eigen::Vector3d size_m(0.09, 0.035, 0.05);
  const sim::ObjectSpec box = test::box(size_m);
  sim::BulletWorld world;
  Eigen::Isometry3d T_base_box = Eigen::Isometry3d::Identity();
  T_base_box.linear() = Eigen::AngleAxisd(kYaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T_base_box.translation() = Eigen::Vector3d(0.45, 0.02, world.table_top_z_m() + size_m.z() / 2);
  world.add_object(box, T_base_box);

  // Camera 0.35 m above the table looking straight down (the open loop's view).
  Eigen::Isometry3d T_base_camera = Eigen::Isometry3d::Identity();
  T_base_camera.linear() << 0, -1, 0, -1, 0, 0, 0, 0, -1;
  T_base_camera.translation() = Eigen::Vector3d(0.45, 0.0, world.table_top_z_m() + 0.35);
  const CameraIntrinsics k = sr300_intrinsics(640, 480);
  sim::DepthRendererOptions ro;
  ro.backend = "raycast";  // no display needed
  const auto renderer = sim::make_depth_renderer(ro);
  sim::RenderMeshCache cache;
  const sim::RenderedDepth clean =
      renderer->render(sim::collect_render_scene(world, cache), k, T_base_camera);
  const DepthImage depth = sim::apply_sr300_model(clean, k, sim::Sr300Options{}, 3, 0);
  const auto dir = test::scratch_dir("shipped_model_box");
  write_npy(dir / "box_depth_m.npy", {depth.height, depth.width}, depth.depth_m.data());

  const auto r =
      test::run_ggtwin("detect --depth " + (dir / "box_depth_m.npy").string() + " --json --top 3");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output.substr(r.output.find('{')));
  ASSERT_FALSE(j["grasps"].empty()) << r.output;
  const auto& g = j["grasps"][0];
  const double u = g["col"].get<double>(), v = g["row"].get<double>();

  // On the box: the pixel sees the box top (5 cm above the table), not the table.
  const float z = depth.at(static_cast<int>(std::lround(v)), static_cast<int>(std::lround(u)));
  EXPECT_LT(z, 0.35f - 0.03f) << "grasp at (" << u << ", " << v << ") sees depth " << z;
  // One of the three across the short side: its opening along the box's short axis.
  const Eigen::Isometry3d T_camera_base = T_base_camera.inverse();
  const Eigen::Vector3d short_axis_base = T_base_box.linear() * Eigen::Vector3d::UnitY();
  const Eigen::Vector3d c = T_base_box.translation() + Eigen::Vector3d(0, 0, size_m.z() / 2);
  const Eigen::Vector2d p0 = k.project(T_camera_base * c);
  const Eigen::Vector2d p1 = k.project(T_camera_base * (c + 0.02 * short_axis_base));
  const double expected = std::atan2(-(p1.y() - p0.y()), p1.x() - p0.x());
  double best_gap = M_PI;
  for (const auto& cand : j["grasps"]) {
    best_gap = std::min(best_gap, grasp_angle_gap(cand["angle"].get<double>(), expected));
  }
  EXPECT_LT(best_gap, 30.0 * M_PI / 180.0) << r.output << "expected angle " << expected;
  // Wide enough for the 35 mm side, within the KG-2's reach.
  const double px_per_m = k.fx / 0.30;
  EXPECT_GT(g["width_px"].get<double>(), 0.030 * px_per_m);
  EXPECT_LT(g["width_px"].get<double>(), 0.110 * px_per_m);
}

}  // namespace
}  // namespace ggtwin
