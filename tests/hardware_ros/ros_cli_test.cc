// End to end through the ggtwin CLI: a grasp attempt with camera, arm and gripper on
// the ROS bridge, and what happens when the camera or the driver goes away.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>

#include "ros_graph.h"
#include "ros_test_env.h"
#include "test_paths.h"

namespace ggtwin {
namespace {

using test::Child;
using test::eventually;

bool has_plugin(const std::string& name) {
  return std::filesystem::exists(std::filesystem::path(GGTWIN_PLUGIN_OUTPUT_DIR) /
                                 ("libggtwin_plugin_" + name + ".so"));
}

// closed_loop where it is built, open_loop otherwise.
std::string controller_yaml() {
  if (has_plugin("closed_loop")) return "controller:\n  plugin: closed_loop\n";
  return "controller:\n  plugin: open_loop\n  pregrasp_height_m: 0.12\n  max_linear_mps: 0.15\n";
}

std::filesystem::path write_scenario(const std::filesystem::path& dir, int max_cycles) {
  const auto file = dir / "real_ros_test.yaml";
  std::ofstream(file) << "name: ros_bridge_e2e\nseed: 1\n"
                         "protocol:\n  kind: smoke\n  max_cycles: "
                      << max_cycles
                      << "\n  control_rate_hz: 50\n"
                         "safety:\n  max_linear_mps: 0.1\n"
                         "  workspace_min_m: [-0.4, -0.4, 0.0]\n"
                         "  workspace_max_m: [0.4, 0.4, 0.7]\n"
                         "camera:\n  plugin: ros_camera\n  startup_timeout_s: 60\n"
                         "arm:\n  plugin: ros_arm\n  armed: true\n  startup_timeout_s: 60\n"
                         "gripper:\n  plugin: ros_gripper\n  startup_timeout_s: 60\n"
                         "detector:\n  plugin: nearest_surface_detector\n"
                      << controller_yaml();
  return file;
}

struct Graph {
  Graph(const std::filesystem::path& dir, const std::string& tag,
        const std::vector<std::string>& env = {})
      : log(dir / "twists.txt"),
        driver({test::ros_node("stand_in_kinova_driver").string(), "log=" + log.string(),
                "__name:=driver_" + tag},
               dir / "driver.out", env),
        camera(std::make_unique<Child>(
            std::vector<std::string>{test::ros_node("stand_in_camera_node").string(),
                                     "__name:=camera_" + tag},
            dir / "camera.out", env)) {}
  std::filesystem::path log;
  Child driver;
  std::unique_ptr<Child> camera;
};

Child run_ggtwin(const std::filesystem::path& scenario, const std::filesystem::path& dir,
                 const std::vector<std::string>& env = {}) {
  return Child(
      {test::ggtwin_exe().string(), "run", scenario.string(), "--out", (dir / "out").string()},
      dir / "ggtwin.out", env);
}

TEST(RosBridgeCli, AGraspAttemptRunsEndToEndThroughTheBridge) {
  const auto dir = test::scratch_dir("ros_e2e");
  Graph g(dir, "e2e");
  const auto t0 = std::chrono::steady_clock::now();
  Child run = run_ggtwin(write_scenario(dir, 3000), dir);
  const auto rc = run.wait(180.0);
  const double took_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("[ e2e ] ggtwin over ROS took %.1f s (controller %s)\n", took_s,
              has_plugin("closed_loop") ? "closed_loop" : "open_loop");
  ASSERT_TRUE(rc.has_value()) << "ggtwin did not end: " << run.output();
  EXPECT_EQ(*rc, 0) << run.output();
  EXPECT_NE(run.output().find("finished"), std::string::npos) << run.output();
  const auto twists = test::read_twist_log(g.log);
  int moving = 0;
  for (const auto& t : twists) moving += t.zero() ? 0 : 1;
  EXPECT_GT(moving, 10) << "the arm never moved";
  ASSERT_FALSE(twists.empty());
  EXPECT_TRUE(twists.back().zero()) << "the last command must be zero";
  // Never beyond the scenario's safety limit (0.1 m/s, below the controller's 0.15).
  double fastest_mps = 0.0;
  for (const auto& t : twists) {
    fastest_mps =
        std::max(fastest_mps, std::sqrt(t.v[0] * t.v[0] + t.v[1] * t.v[1] + t.v[2] * t.v[2]));
  }
  EXPECT_LE(fastest_mps, 0.1 + 1e-5);
  EXPECT_GT(fastest_mps, 0.05);
  // The grasp found is on the stand-in camera's box (centre 0.03, 0.02; top at 0.10 m).
  std::ifstream in(dir / "out" / "summary.json");
  const auto summary = nlohmann::json::parse(in);
  ASSERT_FALSE(summary["detections"].empty());
  const auto& p = summary["detections"][0]["position_m"];
  EXPECT_NEAR(p[0].get<double>(), 0.03, 0.02);
  EXPECT_NEAR(p[1].get<double>(), 0.02, 0.05);
  EXPECT_NEAR(p[2].get<double>(), 0.10, 0.01);
  EXPECT_TRUE(summary["finished"].get<bool>());
}

// Starts an attempt on `g`, waits for the arm to move, then calls `lose`. The run must
// end with `reason`; where `stop_within_s` >= 0 the driver must also have been sent only
// zero from that long after the loss on (plus one slow cycle of slack).
void lose_mid_attempt(const std::filesystem::path& dir, Graph& g, const std::function<void()>& lose,
                      const std::string& reason, double stop_within_s,
                      const std::vector<std::string>& env = {}) {
  Child run = run_ggtwin(write_scenario(dir, 100000), dir, env);
  ASSERT_TRUE(eventually(
      [&] {
        for (const auto& t : test::read_twist_log(g.log))
          if (!t.zero()) return true;
        return run.poll().has_value();
      },
      120.0))
      << run.output();
  ASSERT_FALSE(run.poll().has_value()) << run.output();
  const double lost_at_s = test::wall_now_s();
  lose();
  const auto rc = run.wait(60.0);
  ASSERT_TRUE(rc.has_value()) << "ggtwin did not end after the loss";
  EXPECT_NE(*rc, 0);
  EXPECT_NE(run.output().find(reason), std::string::npos) << run.output();
  if (stop_within_s < 0.0) return;
  const auto twists = test::read_twist_log(g.log);
  ASSERT_FALSE(twists.empty());
  EXPECT_TRUE(twists.back().zero());
  for (const auto& t : twists) {
    if (t.wall_s > lost_at_s + stop_within_s + 1.0) {
      EXPECT_TRUE(t.zero()) << "moving at " << t.wall_s;
    }
  }
}

TEST(RosBridgeCli, LosingTheCameraStopsTheArmAndEndsTheAttemptWithTheReason) {
  const auto dir = test::scratch_dir("ros_loss_camera");
  Graph g(dir, "camera");
  // The frame timeout is 0.5 s.
  lose_mid_attempt(
      dir, g, [&] { g.camera.reset(); }, "no depth image on /camera/depth/image_rect_raw", 0.5);
}

TEST(RosBridgeCli, LosingTheDriverEndsTheAttemptWithTheReason) {
  const auto dir = test::scratch_dir("ros_loss_driver");
  Graph g(dir, "driver");
  lose_mid_attempt(
      dir, g, [&] { g.driver.terminate(); }, "kinova driver gone?", -1.0);
}

TEST(RosBridgeCli, LosingTheMasterStopsTheArmAndEndsTheAttemptWithTheReason) {
  // A master of this test's own: the suite's stays up for the other tests.
  const auto dir = test::scratch_dir("ros_loss_master");
  const int port = test::free_loopback_port();
  const std::vector<std::string> env{"ROS_MASTER_URI=http://127.0.0.1:" + std::to_string(port) +
                                     "/"};
  auto master = std::make_unique<Child>(
      std::vector<std::string>{GGTWIN_ROSMASTER, "--core", "-p", std::to_string(port)},
      dir / "rosmaster.log");
  ASSERT_TRUE(eventually([port] { return test::port_open(port); }, 60.0)) << master->output();
  Graph g(dir, "master", env);
  // Two missed checks at 2 Hz: seen gone within about 1 s.
  lose_mid_attempt(
      dir, g, [&] { master.reset(); }, "ROS master at", 1.0, env);
}

TEST(RosBridgeCli, NoMasterIsAClearInputError) {
  const auto dir = test::scratch_dir("ros_no_master");
  Child run = run_ggtwin(
      write_scenario(dir, 10), dir,
      {"ROS_MASTER_URI=http://127.0.0.1:" + std::to_string(test::free_loopback_port()) + "/"});
  const auto rc = run.wait(120.0);
  ASSERT_TRUE(rc.has_value());
  EXPECT_EQ(*rc, 2) << run.output();
  EXPECT_NE(run.output().find("no ROS master at"), std::string::npos) << run.output();
}

}  // namespace
}  // namespace ggtwin
