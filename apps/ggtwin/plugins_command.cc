// `ggtwin plugins [--json]`: every plugin found on the search path.
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "ggtwin/plugin_registry.h"

namespace ggtwin::cli {

void add_plugins_command(CLI::App& app, Runner& run) {
  auto* cmd = app.add_subcommand("plugins",
                                 "List the plugins found (GGTWIN_PLUGIN_PATH, beside the "
                                 "executable, build and install trees)");
  auto json = std::make_shared<bool>(false);
  auto problems = std::make_shared<bool>(false);
  cmd->add_flag("--json", *json, "Print a JSON array of {name, kind, abi, path, description}");
  cmd->add_flag("--problems", *problems, "Also list libraries that were refused, and why");
  cmd->callback([&run, json, problems] {
    run = [json, problems] {
      const PluginRegistry registry = PluginRegistry::discover();
      if (*json) {
        nlohmann::json out = nlohmann::json::array();
        for (const auto& p : registry.plugins()) {
          const auto& d = p.descriptor();
          out.push_back({{"name", d.name},
                         {"kind", to_string(d.kind)},
                         {"abi", d.abi_version},
                         {"path", d.path.string()},
                         {"description", d.description}});
        }
        std::cout << out.dump(2) << "\n";
      } else {
        for (const auto& p : registry.plugins()) {
          const auto& d = p.descriptor();
          std::cout << std::left << std::setw(11) << to_string(d.kind) << std::setw(28) << d.name
                    << d.description << "\n    " << d.path.string() << "\n";
        }
        if (registry.plugins().empty()) std::cout << "no plugins found\n";
      }
      if (*problems || registry.plugins().empty()) {
        for (const auto& e : registry.problems()) std::cerr << "refused: " << e << "\n";
      }
      return 0;
    };
  });
}

}  // namespace ggtwin::cli
