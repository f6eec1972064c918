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

// A parameter subtree as text, for comparing two files' settings.
std::string text_of(const ParamNodePtr& n) {
  if (!n) return "absent";
  switch (n->kind) {
    case ParamNode::Kind::null:
      return "null";
    case ParamNode::Kind::scalar:
      return n->as_string();
    case ParamNode::Kind::list: {
      std::string out = "[";
      for (const auto& item : n->items) out += text_of(item) + ",";
      return out + "]";
    }
    case ParamNode::Kind::map: {
      std::string out = "{";
      for (const auto& [k, v] : n->entries) out += k + ":" + text_of(v) + ",";
      return out + "}";
    }
  }
  return "?";
}

TEST(RealScenarios, SelectTheHardwarePluginsOneLinePerRole) {
  const PluginRegistry registry =
      PluginRegistry::discover({std::filesystem::path(GGTWIN_PLUGIN_OUTPUT_DIR)});
  const struct {
    const char* file;
    const char* twin_file;
    const char* camera;
    const char* arm;
    const char* gripper;
  } cases[] = {
      {"real_sdk.yaml", "smoke_twin.yaml", "realsense_camera", "kinova_arm", "kinova_gripper"},
      {"real_ros.yaml", "smoke_twin.yaml", "ros_camera", "ros_arm", "ros_gripper"},
      {"real_static_household.yaml", "static_household.yaml", "realsense_camera", "kinova_arm",
       "kinova_gripper"}};
  for (const auto& c : cases) {
    SCOPED_TRACE(c.file);
    const Scenario twin = load_scenario(scenario(c.twin_file));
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
    EXPECT_EQ(s.role(PluginKind::world), nullptr) << "a real rig has no world";
    // The protocol's settings that decide what is attempted are the twin's.
    for (const char* key : {"object_sets", "objects", "trials", "controllers", "sigmas"})
      EXPECT_EQ(text_of(s.protocol_params.node()->find(key)),
                text_of(twin.protocol_params.node()->find(key)))
          << key;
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
