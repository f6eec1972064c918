// `ggtwin run SCENARIO.yaml [--out DIR] [--seed S]`: validates and runs a scenario.
#include <iostream>

#include "commands.h"
#include "ggtwin/plugin_registry.h"
#include "ggtwin/protocol.h"
#include "ggtwin/scenario.h"

namespace ggtwin::cli {

namespace {
struct RunArgs {
  std::string scenario;
  std::string out;
  std::optional<std::uint64_t> seed;
};
}  // namespace

void add_run_command(CLI::App& app, Runner& run) {
  auto* cmd = app.add_subcommand("run", "Validate and run a scenario file");
  auto args = std::make_shared<RunArgs>();
  cmd->add_option("scenario", args->scenario, "Scenario YAML file")->required();
  cmd->add_option("--out", args->out, "Folder for results (summary.json, ...)");
  cmd->add_option("--seed", args->seed, "Override the scenario's seed");
  cmd->callback([&run, args] {
    run = [args] {
      const Scenario scenario = load_scenario(args->scenario);
      const PluginRegistry registry = PluginRegistry::discover();
      check_plugins_available(scenario, registry);
      RunOptions options;
      options.out_dir = args->out;
      options.seed = args->seed;
      return run_scenario(scenario, registry, options, std::cout);
    };
  });
}

}  // namespace ggtwin::cli
