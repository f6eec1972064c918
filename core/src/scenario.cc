#include "ggtwin/scenario.h"

#include <fstream>
#include <sstream>

#include "ggtwin/error.h"
#include "ggtwin/plugin_registry.h"

namespace ggtwin {
namespace {

const char* const kTopLevelKeys[] = {"name",       "description", "seed",    "protocol",
                                     "camera",     "arm",         "gripper", "detector",
                                     "controller", "world",       "safety"};

std::string join_names(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s.empty() ? "none found" : s;
}

}  // namespace

const RoleBinding* Scenario::role(PluginKind kind) const {
  auto it = roles.find(kind);
  return it == roles.end() ? nullptr : &it->second;
}

Scenario parse_scenario(const std::string& yaml_text, const std::filesystem::path& file) {
  Scenario s;
  s.file = file;
  const std::string label = file.string();
  s.root = parse_yaml_tree(yaml_text, label);
  if (s.root->kind != ParamNode::Kind::map) {
    s.root->mark = SourceMark{label, 1, 1};
    s.root->fail("a scenario must be a YAML map (name, seed, protocol and one entry per role)");
  }
  for (const auto& [key, node] : s.root->entries) {
    bool known = false;
    for (const char* k : kTopLevelKeys) known = known || key == k;
    if (!known) {
      node->fail("unknown key '" + key +
                 "' (expected name, description, seed, protocol, camera, arm, gripper, detector, "
                 "controller, world, safety)");
    }
  }
  const std::filesystem::path base = file.has_parent_path() ? file.parent_path() : ".";
  Params top(s.root, base);
  s.name = top.get_string("name", file.stem().string());
  s.description = top.get_string("description", "");
  const std::int64_t seed = top.get_int("seed", 0);
  if (seed < 0) top.fail("seed", "seed must be non-negative");
  s.seed = static_cast<std::uint64_t>(seed);

  Params protocol = top.child("protocol");
  if (!top.has("protocol")) top.fail("protocol", "missing required key 'protocol'");
  s.protocol = protocol.get_string("kind");
  protocol.node()->find("kind")->used = true;
  s.protocol_params = protocol;
  // Checked here, so a bad limit is refused before any plugin touches hardware.
  if (auto safety = s.root->find("safety")) {
    if (safety->kind != ParamNode::Kind::map) safety->fail("'safety' must be a map of limits");
    safety->used = true;
  }
  s.safety = parse_safety_config(top.child("safety"));

  for (PluginKind kind : kAllPluginKinds) {
    const std::string key = to_string(kind);
    auto node = s.root->find(key);
    if (!node) continue;
    node->used = true;
    RoleBinding b;
    b.kind = kind;
    if (node->kind == ParamNode::Kind::scalar) {
      // Shorthand "camera: file_camera": a plugin with default parameters.
      b.plugin = node->scalar;
      b.mark = node->mark;
      auto empty = std::make_shared<ParamNode>();
      empty->kind = ParamNode::Kind::map;
      empty->mark = node->mark;
      empty->path = key;
      b.params = Params(empty, base);
    } else if (node->kind == ParamNode::Kind::map) {
      auto plugin = node->find("plugin");
      if (!plugin) node->fail("role '" + key + "' needs a 'plugin' key naming the plugin");
      b.plugin = plugin->as_string();
      b.mark = plugin->mark;
      b.params = Params(node, base);
    } else {
      node->fail("role '" + key + "' must be a plugin name or a map with 'plugin'");
    }
    s.roles.emplace(kind, std::move(b));
  }
  return s;
}

Scenario load_scenario(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) {
    throw InputError(file.string() + ": scenario file not found");
  }
  std::ifstream in(file);
  if (!in) throw InputError(file.string() + ": cannot read scenario file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return parse_scenario(buffer.str(), file);
}

void check_plugins_available(const Scenario& scenario, const PluginRegistry& registry) {
  for (const auto& [kind, binding] : scenario.roles) {
    const LoadedPlugin* p = registry.find(binding.plugin);
    const std::string role = to_string(kind);
    if (p == nullptr) {
      throw ConfigError(binding.mark.str() + ": no plugin named '" + binding.plugin + "' (at " +
                        role + ".plugin; " + role +
                        " plugins available: " + join_names(registry.names_of_kind(kind)) + ")");
    }
    if (p->descriptor().kind != kind) {
      throw ConfigError(binding.mark.str() + ": plugin '" + binding.plugin + "' is a " +
                        to_string(p->descriptor().kind) + " plugin, not a " + role + " (at " +
                        role + ".plugin)");
    }
  }
}

}  // namespace ggtwin
