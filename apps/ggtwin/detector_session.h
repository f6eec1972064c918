// A detector plugin created from the registry and configured from command-line flags,
// exactly as a scenario would configure it (unknown keys are still refused).
#pragma once

#include <memory>
#include <string>

#include "ggtwin/grasp_detector.h"
#include "ggtwin/managed_plugin.h"
#include "ggtwin/plugin_registry.h"

namespace ggtwin::cli {

class DetectorSession {
 public:
  // yaml_params: the plugin's parameter map as YAML text (built from flags).
  DetectorSession(const std::string& plugin_name, const std::string& yaml_params);
  GraspDetector& detector() { return managed_->as<GraspDetector>(); }

 private:
  PluginRegistry registry_;
  SteadyClock clock_;
  std::unique_ptr<ManagedPlugin> managed_;
};

}  // namespace ggtwin::cli
