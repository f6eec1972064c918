// `ggtwin plugins [--json]`: every plugin found on the search path; with --params NAME
// the parameters that plugin reads (plugin_params_print.h).
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "ggtwin/plugin_registry.h"
#include "plugin_params_print.h"

namespace ggtwin::cli {

void add_plugins_command(CLI::App& app, Runner& run) {
  auto* cmd = app.add_subcommand("plugins",
                                 "List the plugins found (GGTWIN_PLUGIN_PATH, beside the "
                                 "executable, build and install trees)");
  auto json = std::make_shared<bool>(false);
  auto problems = std::make_shared<bool>(false);
  auto params = std::make_shared<std::string>();
  auto markdown = std::make_shared<bool>(false);
  cmd->add_flag("--json", *json,
                "Print a JSON array of {name, kind, abi, path, description}; with --params, "
                "of {key, type, default, unit, meaning}");
  cmd->add_flag("--problems", *problems, "Also list libraries that were refused, and why");
  auto* params_opt = cmd->add_option(
      "--params", *params,
      "List the parameters plugin NAME reads: type, default, unit and meaning, recorded "
      "from its configure()");
  params_opt->type_name("NAME");
  cmd->add_flag("--markdown", *markdown,
                "With --params: print the Markdown section docs/parameters.md holds")
      ->needs(params_opt)
      ->excludes("--json");
  cmd->callback([&run, json, problems, params, params_opt, markdown] {
    run = [json, problems, params, params_opt, markdown] {
      const PluginRegistry registry = PluginRegistry::discover();
      if (params_opt->count() > 0) {
        const PluginParams described = describe_plugin_params(registry, *params);
        if (!described.stopped.empty()) {
          std::cerr << "ggtwin: warning: " << *params
                    << " stopped configuring in describe mode, so keys read after that are "
                       "missing: "
                    << described.stopped << "\n";
        }
        const ParamsFormat format = *json       ? ParamsFormat::json
                                    : *markdown ? ParamsFormat::markdown
                                                : ParamsFormat::table;
        print_plugin_params(described, format, std::cout);
        return 0;
      }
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
