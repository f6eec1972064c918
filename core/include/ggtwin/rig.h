// The plugins of one run, configured and activated in dependency order (world first,
// so the sim camera, arm and gripper can share it) and unwound in reverse.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>

#include "ggtwin/arm.h"
#include "ggtwin/clock.h"
#include "ggtwin/controller.h"
#include "ggtwin/depth_camera.h"
#include "ggtwin/grasp_detector.h"
#include "ggtwin/gripper.h"
#include "ggtwin/managed_plugin.h"
#include "ggtwin/scenario.h"
#include "ggtwin/shared_resources.h"
#include "ggtwin/world.h"

namespace ggtwin {

class PluginRegistry;

class Rig {
 public:
  // Creates, configures and activates every role the scenario names. Throws
  // ConfigError for bad parameters (file:line:col), PluginError for plugin failures.
  Rig(const Scenario& scenario, const PluginRegistry& registry, std::uint64_t seed);
  Rig(const Rig&) = delete;
  Rig& operator=(const Rig&) = delete;
  ~Rig();

  [[nodiscard]] bool has(PluginKind kind) const { return plugins_.count(kind) != 0; }
  // The role's interface; throws ConfigError naming the scenario when it is missing.
  [[nodiscard]] DepthCamera& camera() const;
  [[nodiscard]] Arm& arm() const;
  [[nodiscard]] Gripper& gripper() const;
  [[nodiscard]] GraspDetector& detector() const;
  [[nodiscard]] Controller& controller() const;
  [[nodiscard]] World* world() const;
  [[nodiscard]] const Clock& clock() const;
  [[nodiscard]] std::string plugin_name(PluginKind kind) const;
  [[nodiscard]] const Scenario& scenario() const { return scenario_; }

 private:
  void build(const PluginRegistry& registry, std::uint64_t seed);
  void teardown();
  [[nodiscard]] const ManagedPlugin& get(PluginKind kind) const;
  const Scenario& scenario_;
  SharedResources shared_;  // declared before the plugins: it outlives them
  std::map<PluginKind, std::unique_ptr<ManagedPlugin>> plugins_;
  std::vector<PluginKind> order_;
  SteadyClock wall_clock_;
};

}  // namespace ggtwin
