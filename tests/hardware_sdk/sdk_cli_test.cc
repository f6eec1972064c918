// An attempt end to end through the ggtwin CLI on the SDK plugins, the vendor libraries
// being the fakes: the same scenario as the twin's but for the plugin lines.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_process.h"
#include "ggtwin/npy.h"
#include "test_paths.h"

namespace ggtwin {
namespace {

// A table 0.45 m below the camera with a 4 cm x 10 cm block 8 cm tall in the middle.
std::filesystem::path write_table_frames() {
  const auto dir = test::scratch_dir("sdk_cli_frames");
  std::vector<float> d(640 * 480, 0.45f);
  for (int r = 190; r < 290; ++r)
    for (int c = 300; c < 340; ++c) d[static_cast<std::size_t>(r * 640 + c)] = 0.37f;
  write_npy(dir / "frame_0.npy", {480, 640}, d.data());
  return dir;
}

TEST(SdkCli, AnAttemptRunsEndToEndOnTheSdkPlugins) {
  const auto dir = test::scratch_dir("sdk_cli");
  setenv("FAKE_RS2_DEPTH_DIR", write_table_frames().c_str(), 1);
  std::ofstream(dir / "real_sdk_test.yaml")
      << "name: sdk_e2e\nseed: 1\nprotocol:\n  kind: smoke\n  max_cycles: 3000\n"
         "  control_rate_hz: 100\n"
         "safety:\n  max_linear_mps: 0.1\n"
         "camera:\n  plugin: realsense_camera\n  library: " GGTWIN_FAKE_RS2
         "\n"
         "arm:\n  plugin: kinova_arm\n  library: " GGTWIN_FAKE_KINOVA
         "\n  armed: true\n"
         "gripper:\n  plugin: kinova_gripper\n  library: " GGTWIN_FAKE_KINOVA
         "\n"
         "detector: nearest_surface_detector\n"
         "controller:\n  plugin: open_loop\n  pregrasp_height_m: 0.12\n";
  const auto r = test::run_ggtwin("run " + (dir / "real_sdk_test.yaml").string() + " --out " +
                                  (dir / "out").string());
  unsetenv("FAKE_RS2_DEPTH_DIR");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  std::ifstream in(dir / "out" / "summary.json");
  ASSERT_TRUE(in) << r.output;
  const auto s = nlohmann::json::parse(in);
  EXPECT_TRUE(s["finished"].get<bool>()) << r.output;
  EXPECT_EQ(s["plugins"]["camera"], "realsense_camera");
  EXPECT_EQ(s["plugins"]["arm"], "kinova_arm");
  ASSERT_FALSE(s["detections"].empty());
  // The block top: 8 cm above the table seen 0.45 m away.
  const double block_z = s["detections"][0]["position_m"][2].get<double>();
  const double table_z = 0.4 + 0.08 - 0.45;  // tool height + camera offset - depth (approx.)
  EXPECT_GT(block_z, table_z + 0.04) << r.output;
}

}  // namespace
}  // namespace ggtwin
