// Loading a real plugin library from the build tree and running its lifecycle in the
// test's own process (GGTWIN_PLUGIN_OUTPUT_DIR: the build tree's plugin folder).
#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include "ggtwin/clock.h"
#include "ggtwin/logging.h"
#include "ggtwin/managed_plugin.h"
#include "ggtwin/plugin_loader.h"
#include "ggtwin/shared_resources.h"

namespace ggtwin::test {

inline std::filesystem::path plugin_path(const std::string& name) {
  return std::filesystem::path(GGTWIN_PLUGIN_OUTPUT_DIR) / ("libggtwin_plugin_" + name + ".so");
}

// One plugin instance, configured from inline YAML; unwound on destruction.
struct PluginUnderTest {
  PluginUnderTest(const std::string& name, PluginKind kind)
      : loaded(load_plugin_library(plugin_path(name))),
        managed(std::make_unique<ManagedPlugin>(loaded.create(), kind, name)) {}
  void configure(const std::string& yaml) {
    PluginContext ctx;
    ctx.role = "under_test";
    ctx.params = Params::from_yaml(yaml, "inline");
    ctx.clock = &clock;
    ctx.logger = get_logger("test");
    ctx.shared = shared;
    managed->configure(ctx);
  }
  template <class I>
  I& as() {
    return managed->as<I>();
  }
  LoadedPlugin loaded;
  SteadyClock clock;
  SharedResources* shared = nullptr;  // a rig's store, where a test shares one
  std::unique_ptr<ManagedPlugin> managed;
};

}  // namespace ggtwin::test
