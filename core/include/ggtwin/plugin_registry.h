// Finds plugins: $GGTWIN_PLUGIN_PATH (colon-separated) first, then the folder beside
// the running executable (../lib/ggtwin/plugins), the build tree, and the install prefix.
// The first library with a given plugin name wins.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "ggtwin/plugin_loader.h"

namespace ggtwin {

std::vector<std::filesystem::path> plugin_search_path();

class PluginRegistry {
 public:
  // Scans the search path (or the given folders) for lib*ggtwin_plugin_*.so files.
  static PluginRegistry discover();
  static PluginRegistry discover(const std::vector<std::filesystem::path>& folders);

  [[nodiscard]] const std::vector<LoadedPlugin>& plugins() const { return plugins_; }
  // Libraries that looked like plugins but were refused, with the reason, for logs.
  [[nodiscard]] const std::vector<std::string>& problems() const { return problems_; }
  [[nodiscard]] const LoadedPlugin* find(const std::string& name) const;
  // Names of plugins of a kind, for "did you mean" messages.
  [[nodiscard]] std::vector<std::string> names_of_kind(PluginKind kind) const;

 private:
  std::vector<LoadedPlugin> plugins_;
  std::vector<std::string> problems_;
};

}  // namespace ggtwin
