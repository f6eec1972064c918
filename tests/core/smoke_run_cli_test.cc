// The smoke protocol end to end through real plugins: recorded depth -> detector ->
// open-loop controller -> kinematic arm and gripper, on simulated time.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_process.h"
#include "kinematic_box_scene.h"

namespace ggtwin {
namespace {

TEST(SmokeRun, OpenLoopAttemptFinishesAndClosesAcrossTheBox) {
  const auto dir = test::scratch_dir("smoke_run");
  std::filesystem::create_directories(dir / "frames");
  test::write_box_scene(dir / "frames" / "000.npy");
  std::ofstream(dir / "s.yaml")
      << "name: smoke_test\nseed: 5\nprotocol: {kind: smoke, max_cycles: 3000}\n"
      << test::kKinematicBoxRoles;
  const auto r =
      test::run_ggtwin("run " + (dir / "s.yaml").string() + " --out " + (dir / "out").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream in(dir / "out" / "summary.json");
  const auto s = nlohmann::json::parse(in);
  EXPECT_TRUE(s["finished"].get<bool>());
  // Camera looks straight down from the tool (rotated pi about x): the box centre
  // (u 79.5, v 59.5) is right below, its top 0.45 m from the camera.
  const auto& g = s["detections"][0];
  EXPECT_NEAR(g["position_m"][0].get<double>(), 0.0, 1e-3);
  EXPECT_NEAR(g["position_m"][1].get<double>(), 0.0, 1e-3);
  EXPECT_NEAR(g["position_m"][2].get<double>(), 0.10, 1e-3);
  // The box is long along u (base x), so the gripper closes along base y.
  EXPECT_NEAR(std::abs(g["angle_rad"].get<double>()), M_PI / 2, 1e-3);
  EXPECT_NEAR(s["final_tool_pose"]["xyz_m"][2].get<double>(), 0.55, 0.005);
  EXPECT_NEAR(s["final_gripper_width_m"].get<double>(), 0.0, 1e-9);
  std::vector<std::string> phases;
  for (const auto& p : s["phases"]) phases.push_back(p["phase"].get<std::string>());
  EXPECT_EQ(phases, (std::vector<std::string>{"pregrasp", "descend", "close", "lift", "done"}));
}

TEST(SmokeRun, SameSeedGivesTheSameSummary) {
  const auto dir = test::scratch_dir("smoke_repeat");
  std::filesystem::create_directories(dir / "frames");
  test::write_box_scene(dir / "frames" / "000.npy");
  std::ofstream(dir / "s.yaml") << R"(protocol: {kind: smoke, max_cycles: 400}
world: kinematic_world
camera: {plugin: file_camera, folder: frames, fx: 200, fy: 200, cx: 79.5, cy: 59.5}
arm: {plugin: kinematic_arm, start_xyz_m: [0, 0, 0.55]}
gripper: kinematic_gripper
detector: nearest_surface_detector
controller: open_loop
)";
  auto run = [&](const std::string& out) {
    test::run_ggtwin("run " + (dir / "s.yaml").string() + " --out " + (dir / out).string());
    std::ifstream in(dir / out / "summary.json");
    return nlohmann::json::parse(in);
  };
  EXPECT_EQ(run("a").dump(), run("b").dump());
}

}  // namespace
}  // namespace ggtwin
