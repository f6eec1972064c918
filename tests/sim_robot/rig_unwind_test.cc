// A plugin that fails to configure after the twin's arm and gripper exist must unwind
// the rig in reverse order: a clear error and exit 2, never a crash.
#include <gtest/gtest.h>

#include <fstream>

#include "cli_process.h"

namespace ggtwin {
namespace {

TEST(RigUnwind, LatePluginFailureAfterSimArmAndGripperExitsTwoCleanly) {
  const auto dir = test::scratch_dir("rig_unwind");
  std::ofstream(dir / "s.yaml") << R"(protocol: {kind: smoke, max_cycles: 10}
world: {plugin: sim_world, object_sets: [household], objects: [die]}
camera: {plugin: sim_camera, backend: raycast}
arm: sim_arm
gripper: sim_gripper
detector: {plugin: nearest_surface_detector, band_m: -1}
controller: open_loop
)";
  const auto r = test::run_ggtwin("run " + (dir / "s.yaml").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("band_m"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace ggtwin
