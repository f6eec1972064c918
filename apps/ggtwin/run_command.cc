// `ggtwin run SCENARIO.yaml [--out DIR] [--seed S] [--trials N] [--threads T]
// [--objects LIST] [--record failed|all|none] [--operator] [--baseline DIRS] [--shard I/N]`:
// validates and runs a scenario, or each member of a suite file (a YAML map with `suite:`, e.g.
// apps/scenarios/paper.yaml) into DIR/<member>/.
#include <iostream>

#include "commands.h"
#include "ggtwin/error.h"
#include "ggtwin/plugin_registry.h"
#include "ggtwin/protocol.h"
#include "ggtwin/scenario.h"
#include "ggtwin/scenario_suite.h"
#include "shard_option.h"

namespace ggtwin::cli {

namespace {
struct RunArgs {
  std::string scenario;
  std::string out;
  std::optional<std::uint64_t> seed;
  std::optional<std::int64_t> trials;
  int threads = 0;
  std::string objects;
  std::string record = "failed";
  bool ask_operator = false;
  std::string baseline;
  std::string shard;
};

std::vector<std::string> split_names(const std::string& list, const std::string& option) {
  std::vector<std::string> out;
  std::size_t pos = 0;
  while (pos <= list.size() && !list.empty()) {
    const std::size_t comma = list.find(',', pos);
    std::string name =
        list.substr(pos, comma == std::string::npos ? std::string::npos : comma - pos);
    if (name.empty()) throw InputError(option + ": empty name in '" + list + "'");
    out.push_back(name);
    if (comma == std::string::npos) break;
    pos = comma + 1;
  }
  return out;
}
}  // namespace

void add_run_command(CLI::App& app, Runner& run) {
  auto* cmd = app.add_subcommand("run", "Validate and run a scenario file");
  auto args = std::make_shared<RunArgs>();
  cmd->add_option("scenario", args->scenario, "Scenario or suite YAML file")->required();
  cmd->add_option("--out", args->out, "Folder for results (summary.json, ...)");
  cmd->add_option("--seed", args->seed, "Override the scenario's seed");
  cmd->add_option("--trials", args->trials,
                  "Attempts per object (per sigma and controller; runs for clutter)");
  cmd->add_option("--threads", args->threads, "Attempts run in parallel (default: one per core)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--objects", args->objects, "Comma-separated object names to keep");
  cmd->add_option("--record", args->record,
                  "Per-cycle evidence for `ggtwin analyze` (DIR/evidence/): failed, all or none")
      ->check(CLI::IsMember({"failed", "all", "none"}));
  cmd->add_option("--baseline", args->baseline,
                  "Comma-separated static run folders whose attempts stand for this run's "
                  "identical ones (kinematic error's sigma = 0)");
  cmd->add_option("--shard", args->shard,
                  "Run only slice I of N of the jobs (job j in slice j mod N + 1); "
                  "ggtwin merge joins the slices");
  cmd->add_flag("--operator", args->ask_operator,
                "Real rigs: ask the operator each attempt's outcome on the terminal "
                "(held/dropped/missed/collision and a note)");
  cmd->callback([&run, args] {
    run = [args] {
      RunOptions options;
      options.out_dir = args->out;
      options.seed = args->seed;
      if (args->trials && *args->trials <= 0) throw InputError("--trials must be positive");
      options.trials = args->trials;
      options.threads = args->threads;
      options.objects = split_names(args->objects, "--objects");
      options.ask_operator = args->ask_operator;
      if (!args->shard.empty()) options.shard = parse_shard_option(args->shard);
      if (!args->baseline.empty())
        for (const std::string& d : split_names(args->baseline, "--baseline"))
          options.baseline_runs.emplace_back(d);
      options.evidence = args->record == "all"    ? EvidenceRecording::all
                         : args->record == "none" ? EvidenceRecording::none
                                                  : EvidenceRecording::failed;
      if (is_suite_file(args->scenario)) {
        const Suite suite = load_suite(args->scenario);
        return run_suite(suite, PluginRegistry::discover(), options, std::cout);
      }
      const Scenario scenario = load_scenario(args->scenario);
      const PluginRegistry registry = PluginRegistry::discover();
      check_plugins_available(scenario, registry);
      return run_scenario(scenario, registry, options, std::cout);
    };
  });
}

}  // namespace ggtwin::cli
