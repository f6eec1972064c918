// The example scenarios for the robot load, name plugins that exist and are of the
// right kind, and keep the robot disarmed until someone arms it.
#include <gtest/gtest.h>

#include "ggtwin/plugin_loader.h"
#include "ggtwin/plugin_registry.h"
#include "ggtwin/scenario.h"
#include "hw_test_util.h"

namespace ggtwin {
namespace {

std::filesystem::path scenario(const std::string& name) {
  return std::filesystem::path(GGTWIN_TEST_SOURCE_DIR) / ".." / "apps" / "scenarios" / name;
}

TEST(RealScenarios, SelectTheHardwarePluginsOneLinePerRole) {
  const PluginRegistry registry =
      PluginRegistry::discover({std::filesystem::path(GGTWIN_PLUGIN_OUTPUT_DIR)});
  const Scenario twin = load_scenario(scenario("smoke_twin.yaml"));
  const struct {
    const char* file;
    const char* camera;
    const char* arm;
    const char* gripper;
  } cases[] = {{"real_sdk.yaml", "realsense_camera", "kinova_arm", "kinova_gripper"},
               {"real_ros.yaml", "ros_camera", "ros_arm", "ros_gripper"}};
  for (const auto& c : cases) {
    SCOPED_TRACE(c.file);
    // The ROS plugins are built only where roscpp is installed.
    if (registry.find(c.camera) == nullptr && std::string(c.camera) == "ros_camera") continue;
    const Scenario s = load_scenario(scenario(c.file));
    EXPECT_EQ(s.role(PluginKind::camera)->plugin, c.camera);
    EXPECT_EQ(s.role(PluginKind::arm)->plugin, c.arm);
    EXPECT_EQ(s.role(PluginKind::gripper)->plugin, c.gripper);
    // Detector, controller and protocol are the twin's.
    EXPECT_EQ(s.role(PluginKind::detector)->plugin, twin.role(PluginKind::detector)->plugin);
    EXPECT_EQ(s.role(PluginKind::controller)->plugin, twin.role(PluginKind::controller)->plugin);
    EXPECT_EQ(s.protocol, twin.protocol);
    EXPECT_TRUE(s.safety.workspace_base_m.has_value());
    EXPECT_FALSE(s.role(PluginKind::arm)->params.get_bool("armed", true))
        << "an example must not arm the robot";
    // The hardware plugins are built and of their role's kind.
    for (PluginKind k : {PluginKind::camera, PluginKind::arm, PluginKind::gripper}) {
      const LoadedPlugin* p = registry.find(s.role(k)->plugin);
      ASSERT_NE(p, nullptr) << s.role(k)->plugin;
      EXPECT_EQ(p->descriptor().kind, k);
    }
  }
}

}  // namespace
}  // namespace ggtwin
