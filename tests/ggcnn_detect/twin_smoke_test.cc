// One open-loop GG-CNN attempt in the twin (smoke_twin.yaml), through the real
// sim_world, sim_camera (EGL), sim_arm, sim_gripper, ggcnn and open_loop plugins.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_process.h"
#include "ggtwin/npy.h"
#include "ggtwin/shared_data.h"
#include "support/skip_in_ci.h"

namespace ggtwin {
namespace {

TEST(TwinSmoke, OpenLoopAttemptRunsThroughEveryTwinPlugin) {
  if (!find_shared_data("weights/ggcnn_cornell/ggcnn_epoch_23_cornell_statedict.pt")) {
    GGTWIN_SKIP_MISSING_DATA("shared data absent (official GG-CNN weights): " << shared_data_dir());
  }
  const auto out = test::scratch_dir("twin_smoke");
  const auto scenario = std::filesystem::path(GGTWIN_TEST_SOURCE_DIR) / ".." / "apps" /
                        "scenarios" / "smoke_twin.yaml";
  const auto r = test::run_ggtwin("run " + scenario.string() + " --out " + out.string());
  if (r.output.find("no EGL display") != std::string::npos) GGTWIN_SKIP_MISSING_TOOL(r.output);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream in(out / "summary.json");
  const auto s = nlohmann::json::parse(in);
  EXPECT_TRUE(s["finished"].get<bool>());
  EXPECT_EQ(s["plugins"]["camera"], "sim_camera");
  EXPECT_EQ(s["plugins"]["arm"], "sim_arm");
  // The camera's first frame is mostly valid depth at about the start height.
  const NpyArray d = read_npy(out / "first_frame_depth_m.npy");
  ASSERT_EQ(d.shape, (std::vector<std::int64_t>{480, 640}));
  std::vector<float> valid_z;
  for (float z : d.data)
    if (z > 0.3f && z < 0.5f) valid_z.push_back(z);
  ASSERT_GT(valid_z.size(), d.data.size() / 2);
  // The first grasp lies on the die, the only object: within 5 px of a pixel nearer the
  // camera than the table (the frame's median depth) by more than 8 mm, and in the base
  // frame on or just above the table.
  std::nth_element(valid_z.begin(), valid_z.begin() + static_cast<long>(valid_z.size() / 2),
                   valid_z.end());
  const float table_z = valid_z[valid_z.size() / 2];
  ASSERT_FALSE(s["detections"].empty()) << r.output;
  const auto& g = s["detections"][0];
  const double u = g["pixel"]["u_px"].get<double>(), v = g["pixel"]["v_px"].get<double>();
  double nearest_px = 1e9;
  int object_pixels = 0;
  for (int row = 0; row < 480; ++row)
    for (int col = 0; col < 640; ++col) {
      const float z = d.data[static_cast<std::size_t>(row * 640 + col)];
      if (!(z > 0.0f && z < table_z - 0.008f)) continue;
      ++object_pixels;
      nearest_px = std::min(nearest_px, std::hypot(col - u, row - v));
    }
  EXPECT_GT(object_pixels, 50) << "the die is not in the first frame";
  EXPECT_LT(nearest_px, 5.0) << "grasp at (" << u << ", " << v << ") px";
  EXPECT_GT(g["position_m"][2].get<double>(), -0.005);
  EXPECT_LT(g["position_m"][2].get<double>(), 0.05);
  // It ended back at the start height with the gripper closed.
  EXPECT_NEAR(s["final_tool_pose"]["xyz_m"][2].get<double>(), 0.30, 0.01);
}

}  // namespace
}  // namespace ggtwin
