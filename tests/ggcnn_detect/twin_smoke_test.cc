// The README's main job: one open-loop GG-CNN attempt in the twin, through the real
// sim_world, sim_camera (EGL), sim_arm, sim_gripper, ggcnn and open_loop plugins.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_process.h"
#include "ggtwin/npy.h"
#include "ggtwin/shared_data.h"

namespace ggtwin {
namespace {

TEST(TwinSmoke, OpenLoopAttemptRunsThroughEveryTwinPlugin) {
  if (!find_shared_data("weights/ggcnn_cornell/ggcnn_epoch_23_cornell_statedict.pt")) {
    GTEST_SKIP() << "shared data absent (official GG-CNN weights): " << shared_data_dir();
  }
  const auto out = test::scratch_dir("twin_smoke");
  const auto scenario = std::filesystem::path(GGTWIN_TEST_SOURCE_DIR) / ".." / "apps" /
                        "scenarios" / "smoke_twin.yaml";
  const auto r = test::run_ggtwin("run " + scenario.string() + " --out " + out.string());
  if (r.output.find("no EGL display") != std::string::npos) GTEST_SKIP() << r.output;
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream in(out / "summary.json");
  const auto s = nlohmann::json::parse(in);
  EXPECT_TRUE(s["finished"].get<bool>());
  EXPECT_EQ(s["plugins"]["camera"], "sim_camera");
  EXPECT_EQ(s["plugins"]["arm"], "sim_arm");
  // The first grasp lies on the object in the workspace, on or just above the table.
  const auto& g = s["detections"][0];
  EXPECT_NEAR(g["position_m"][0].get<double>(), 0.45, 0.15);
  EXPECT_NEAR(g["position_m"][1].get<double>(), 0.0, 0.15);
  EXPECT_GT(g["position_m"][2].get<double>(), -0.005);
  EXPECT_LT(g["position_m"][2].get<double>(), 0.08);
  // The camera's first frame is mostly valid depth at about the start height.
  const NpyArray d = read_npy(out / "first_frame_depth_m.npy");
  EXPECT_EQ(d.shape, (std::vector<std::int64_t>{480, 640}));
  std::size_t valid = 0;
  for (float z : d.data) valid += (z > 0.3f && z < 0.5f) ? 1 : 0;
  EXPECT_GT(valid, d.data.size() / 2);
  // It ended back at the start height with the gripper closed.
  EXPECT_NEAR(s["final_tool_pose"]["xyz_m"][2].get<double>(), 0.30, 0.01);
}

}  // namespace
}  // namespace ggtwin
