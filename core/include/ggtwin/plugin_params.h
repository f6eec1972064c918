// The parameters a plugin reads, from the code that reads them: the plugin is built
// through the registry and configured in describe mode (Params::describing), which
// records every read. Behind `ggtwin plugins --params NAME` and docs/parameters.md.
#pragma once

#include <string>
#include <vector>

#include "ggtwin/param_record.h"
#include "ggtwin/plugin_kind.h"
#include "ggtwin/plugin_registry.h"

namespace ggtwin {

struct PluginParams {
  std::string name;
  PluginKind kind = PluginKind::camera;
  std::string description;
  std::vector<ParamRecord> params;  // in the order configure reads them
  // Why configure ended before its last read (a validation failure, a missing
  // world); empty when it ran through, i.e. the list is complete.
  std::string stopped;
};

// Configures plugin `name` with an empty parameter map in describe mode, after the
// twin's world (sim_world) for every other role and its arm (sim_arm) for a gripper,
// each with its defaults, as a scenario would configure them: the sim plugins find the
// world and robot they drive. Throws InputError for a name the registry lacks.
PluginParams describe_plugin_params(const PluginRegistry& registry, const std::string& name);

}  // namespace ggtwin
