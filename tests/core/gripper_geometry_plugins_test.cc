// The hand a gripper describes reaches the roles configured after it, and its finger
// keys are checked like every other parameter.
#include <gtest/gtest.h>

#include <string>

#include "ggtwin/error.h"
#include "ggtwin/plugin_registry.h"
#include "ggtwin/rig.h"
#include "ggtwin/scenario.h"

namespace ggtwin {
namespace {

const PluginRegistry& registry() {
  static const PluginRegistry r = [] {
    std::vector<std::filesystem::path> folders = plugin_search_path();
    folders.emplace_back(GGTWIN_TEST_PLUGIN_DIR);
    return PluginRegistry::discover(folders);
  }();
  return r;
}

std::string phase_seen(const std::string& roles) {
  const Scenario sc = parse_scenario("protocol: {kind: smoke}\n" + roles, "hand.yaml");
  Rig rig(sc, registry(), 1);
  return rig.controller().update({}).phase;
}

TEST(GripperGeometry, TheRigHandsTheGrippersHandToTheController) {
  EXPECT_EQ(phase_seen("world: kinematic_world\n"
                       "gripper: {plugin: kinematic_gripper, max_width_m: 0.085, "
                       "finger_width_m: 0.03}\n"
                       "controller: test_hand_probe\n"),
            "0.085 0.03 20");
}

TEST(GripperGeometry, WithoutAGripperTheControllerIsToldThereIsNone) {
  EXPECT_EQ(phase_seen("world: kinematic_world\ncontroller: test_hand_probe\n"), "none");
}

TEST(GripperGeometry, AFingerSizeThatIsNotPositiveIsRefusedByName) {
  try {
    (void)phase_seen(
        "world: kinematic_world\n"
        "gripper: {plugin: kinematic_gripper, finger_thickness_m: 0}\n"
        "controller: test_hand_probe\n");
    FAIL() << "a zero finger thickness was accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("finger_thickness_m"), std::string::npos) << e.what();
  }
}

TEST(GripperGeometry, TipsThatReachPastTheWholeFingerAreRefused) {
  EXPECT_THROW((void)phase_seen("world: kinematic_world\n"
                                "gripper: {plugin: kinematic_gripper, finger_length_m: 0.03, "
                                "tip_below_tool_m: 0.03}\n"
                                "controller: test_hand_probe\n"),
               ConfigError);
}

}  // namespace
}  // namespace ggtwin
