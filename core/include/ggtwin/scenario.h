// A scenario file: which plugin plays each role and with what parameters, the seed
// and the protocol. Structure is validated on load; each plugin's own keys are
// validated when it is configured (unknown keys refused with file:line:column).
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>

#include "ggtwin/params.h"
#include "ggtwin/plugin_kind.h"
#include "ggtwin/safety_limits.h"

namespace ggtwin {

class PluginRegistry;

struct RoleBinding {
  PluginKind kind = PluginKind::camera;
  std::string plugin;  // plugin name
  Params params;       // the role's map without "plugin"
  SourceMark mark;     // of the "plugin" value
};

struct Scenario {
  std::filesystem::path file;
  std::string name;
  std::string description;
  std::uint64_t seed = 0;
  std::string protocol;    // protocol.kind
  Params protocol_params;  // protocol map without "kind"
  std::map<PluginKind, RoleBinding> roles;
  SafetyConfig safety;  // the top-level `safety:` map, applied to every arm command
  ParamNodePtr root;

  [[nodiscard]] const RoleBinding* role(PluginKind kind) const;
};

// Throws ConfigError "file:line:column: message (at key.path)", or InputError when the
// file cannot be read.
Scenario load_scenario(const std::filesystem::path& file);
Scenario parse_scenario(const std::string& yaml_text, const std::filesystem::path& file);

// Every named plugin exists in the registry and is of the role's kind.
void check_plugins_available(const Scenario& scenario, const PluginRegistry& registry);

}  // namespace ggtwin
