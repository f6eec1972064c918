// The control loop applies the scenario's safety limits whatever the plugins: in the
// kinematic twin, a disarmed scenario never moves the arm, and a speed limit below the
// controller's caps how fast it moves.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_process.h"
#include "ggtwin/npy.h"
#include "test_paths.h"

namespace ggtwin {
namespace {

// A depth frame of the test's own: a table 1.5 m below the camera, a block on it.
void write_table_frame(const std::filesystem::path& folder) {
  std::filesystem::create_directories(folder);
  const int w = 640, h = 480;
  std::vector<float> depth_m(static_cast<std::size_t>(w) * h, 1.5f);
  for (int v = 210; v < 270; ++v)
    for (int u = 270; u < 370; ++u) depth_m[static_cast<std::size_t>(v) * w + u] = 1.4f;
  write_npy(folder / "frame_depth.npy", {h, w}, depth_m.data());
}

nlohmann::json run(const std::string& name, const std::string& safety) {
  const auto dir = test::scratch_dir(name);
  write_table_frame(dir / "frames");
  std::ofstream(dir / "s.yaml")
      << "name: " << name
      << "\nseed: 1\nprotocol:\n  kind: smoke\n  max_cycles: 150\n  control_rate_hz: 100\n"
         "world:\n  plugin: kinematic_world\n  step_s: 0.001\n"
         "camera:\n  plugin: file_camera\n"
         "  folder: frames\n"
         "  suffix: _depth.npy\n  fx: 475.0\n  fy: 475.0\n  cx: 319.5\n  cy: 239.5\n"
         "arm:\n  plugin: kinematic_arm\n  start_xyz_m: [0.0, 0.0, 1.50]\n"
         "gripper: kinematic_gripper\ndetector: nearest_surface_detector\n"
         "controller:\n  plugin: open_loop\n  max_linear_mps: 0.25\n"
      << safety;
  const auto r =
      test::run_ggtwin("run " + (dir / "s.yaml").string() + " --out " + (dir / "out").string());
  EXPECT_NE(r.exit_code, -1) << r.output;
  std::ifstream in(dir / "out" / "summary.json");
  if (!in) {
    ADD_FAILURE() << "no summary: " << r.output;
    return {};
  }
  return nlohmann::json::parse(in);
}

double travelled_m(const nlohmann::json& summary) {
  const auto& p = summary["final_tool_pose"]["xyz_m"];
  return std::hypot(p[0].get<double>(), p[1].get<double>(), p[2].get<double>() - 1.5);
}

TEST(SafetyInTheLoop, ADisarmedScenarioNeverMovesTheArm) {
  const auto s = run("safety_disarmed", "safety:\n  armed: false\n");
  ASSERT_FALSE(s.is_null());
  EXPECT_LT(travelled_m(s), 1e-9);
}

TEST(SafetyInTheLoop, TheSpeedLimitCapsTheController) {
  const auto free_run = run("safety_free", "");
  const auto slow = run("safety_slow", "safety:\n  max_linear_mps: 0.02\n");
  ASSERT_FALSE(free_run.is_null());
  ASSERT_FALSE(slow.is_null());
  const double t_s = slow["sim_time_s"].get<double>();
  EXPECT_GT(travelled_m(free_run), 0.05);
  EXPECT_LE(travelled_m(slow), 0.02 * t_s + 1e-6);
  EXPECT_GT(travelled_m(slow), 0.0);
}

}  // namespace
}  // namespace ggtwin
