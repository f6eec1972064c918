// The sim_camera plugin through the real loader: frames at 30 Hz of simulated time,
// stamped and posed, parameters, the world check, the EGL fallback, drops and latency.
#include <gtest/gtest.h>

#include <cmath>

#include "camera_test_util.h"
#include "ggtwin/depth_camera.h"
#include "ggtwin/plugin_registry.h"

namespace ggtwin::sim {
namespace {

std::shared_ptr<DepthCamera> load_camera() {
  static const PluginRegistry registry = PluginRegistry::discover();
  const LoadedPlugin* p = registry.find("sim_camera");
  if (!p) return nullptr;
  return std::dynamic_pointer_cast<DepthCamera>(p->create());
}

PluginContext context(const std::string& yaml, World* world, std::uint64_t seed = 11) {
  PluginContext c;
  c.role = "camera";
  c.params = Params::from_yaml(yaml, "camera.yaml");
  c.seed = seed;
  c.world = world;
  c.clock = world ? &world->clock() : nullptr;
  return c;
}

TEST(SimCameraPlugin, GrabsFramesAt30HzOfSimulatedTime) {
  auto cam = load_camera();
  ASSERT_TRUE(cam) << "sim_camera plugin not found by the loader";
  BulletWorld world;
  world.add_object(test::box_spec({0.1, 0.1, 0.05}), test::at(0.45, 0, 0.025));
  const PluginContext ctx = context("backend: raycast\nwidth: 160\nheight: 120\n", &world);
  cam->configure(ctx);
  EXPECT_NO_THROW(ctx.params.require_all_used());
  cam->activate();
  EXPECT_EQ(cam->intrinsics().width, 160);
  EXPECT_NEAR(cam->intrinsics().fx, sr300_intrinsics().fx / 4, 1e-9);
  std::vector<DepthFrame> frames;
  const Eigen::Isometry3d T = test::looking_down(0.5);
  const double t0 = world.clock().now_s();
  while (world.clock().now_s() < t0 + 1.0 - 1e-9) {  // 1 s of simulated time, 240 steps
    cam->set_mount_pose(T);
    if (auto f = cam->grab()) frames.push_back(std::move(*f));
    world.step();
  }
  ASSERT_EQ(frames.size(), 30u);
  for (std::size_t i = 0; i < frames.size(); ++i) {
    EXPECT_EQ(frames[i].sequence, i);
    EXPECT_NEAR(frames[i].stamp_s - t0, i / 30.0, world.step_s() + 1e-9);
    EXPECT_TRUE(frames[i].T_base_camera.isApprox(T));
    EXPECT_EQ(frames[i].image.width, 160);
  }
  const DepthFrame& f = frames.back();
  EXPECT_NEAR(f.image.at(static_cast<int>(f.intrinsics.cy), static_cast<int>(f.intrinsics.cx)),
              0.45, 0.005);
  cam->grab();                            // t0 + 1 s: the 31st frame is due
  EXPECT_FALSE(cam->grab().has_value());  // nothing new at the same time
  cam->deactivate();
  cam->cleanup();
}

TEST(SimCameraPlugin, RendersWithEglThroughTheLoader) {
  GGTWIN_RENDERER_OR_SKIP(probe, "egl");
  auto cam = load_camera();
  ASSERT_TRUE(cam);
  BulletWorld world;
  cam->configure(context("backend: egl\nimperfections: false\n", &world));
  cam->activate();
  cam->set_mount_pose(test::looking_down(0.4));
  const auto f = cam->grab();
  ASSERT_TRUE(f.has_value());
  EXPECT_EQ(f->image.width, 640);
  EXPECT_NEAR(f->image.at(240, 320), 0.4, 1e-4);
}

TEST(SimCameraPlugin, RefusesAWorldThatIsNotAPhysicsWorld) {
  auto cam = load_camera();
  ASSERT_TRUE(cam);
  PluginContext ctx = context("backend: raycast\n", nullptr);
  try {
    cam->configure(ctx);
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("camera"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("PhysicsWorld"), std::string::npos) << e.what();
  }
}

TEST(SimCameraPlugin, MissingEglIsAnErrorOrTheRaycastFallback) {
  BulletWorld world;
  const std::string no_egl = "backend: egl\negl_platform: device\negl_device: 99\n";
  {
    auto cam = load_camera();
    ASSERT_TRUE(cam);
    try {
      cam->configure(context(no_egl, &world));
      FAIL() << "expected InputError";
    } catch (const InputError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("camera (sim_camera)"), std::string::npos) << m;
      EXPECT_NE(m.find("EGL"), std::string::npos) << m;
    }
  }
  auto cam = load_camera();
  cam->configure(context(no_egl + "allow_fallback: true\nwidth: 80\nheight: 60\n", &world));
  cam->activate();
  cam->set_mount_pose(test::looking_down(0.4));
  const auto f = cam->grab();
  ASSERT_TRUE(f.has_value());
  EXPECT_NEAR(f->image.at(30, 40), 0.4, 0.01);
}

TEST(SimCameraPlugin, DropsAndLatencyForFaultTests) {
  auto cam = load_camera();
  ASSERT_TRUE(cam);
  BulletWorld world;
  cam->configure(
      context("backend: raycast\nwidth: 32\nheight: 24\ndrop_probability: 0.3\n"
              "latency_s: 0.1\n",
              &world));
  cam->activate();
  cam->set_mount_pose(test::looking_down(0.4));
  std::vector<DepthFrame> frames;
  std::vector<double> got_at;
  const double t0 = world.clock().now_s();
  while (world.clock().now_s() < t0 + 4.0) {
    if (auto f = cam->grab()) {
      got_at.push_back(world.clock().now_s());
      frames.push_back(std::move(*f));
    }
    world.step();
  }
  ASSERT_GT(frames.size(), 60u);
  ASSERT_LT(frames.size(), 110u);  // 120 due, about 30 % dropped
  bool gap = false;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    EXPECT_NEAR(got_at[i] - frames[i].stamp_s, 0.1, world.step_s() + 1e-9);
    if (i > 0) gap |= frames[i].sequence > frames[i - 1].sequence + 1;
  }
  EXPECT_TRUE(gap);
}

TEST(SimCameraPlugin, BadParametersAreConfigErrors) {
  BulletWorld world;
  for (const char* yaml :
       {"backend: vulkan\n", "backend: raycast\nrate_hz: 0\n", "backend: raycast\nnear_m: 0.5\n",
        "backend: raycast\nedge_width_px: 0\n"}) {
    auto cam = load_camera();
    ASSERT_TRUE(cam);
    EXPECT_THROW(cam->configure(context(yaml, &world)), ConfigError) << yaml;
  }
}

}  // namespace
}  // namespace ggtwin::sim
