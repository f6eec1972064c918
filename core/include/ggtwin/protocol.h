// An experiment protocol (smoke, static, dynamic, clutter, ...): drives a Rig and
// writes its results. Protocols are looked up by the scenario's protocol.kind.
#pragma once

#include <filesystem>
#include <functional>
#include <istream>
#include <map>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "ggtwin/params.h"
#include "ggtwin/scenario.h"

namespace ggtwin {

class PluginRegistry;

// Which attempts keep their per-cycle evidence (DIR/evidence/, for `ggtwin analyze`).
enum class EvidenceRecording { none, failed, all };

// One factor of an attempt changed, for replays that ask what would have saved it
// (`ggtwin analyze --what-if`). The defaults change nothing.
struct WhatIf {
  double friction_scale = 1.0;  // the objects' friction, from when the fingers start to close
  double force_scale = 1.0;     // the closing force the controller asks of the gripper
  double speed_scale = 1.0;     // every twist the controller commands
  double offset_x_m = 0.0;      // every detected grasp moved in the base frame
  double offset_y_m = 0.0;
  double angle_rad = 0.0;  // every detected grasp turned about base z
  double depth_m = 0.0;    // every detected grasp taken this much deeper
  // > 0: the gripper is sent open once the lift has raised the tool this far, and kept
  // open (a premature release: a controller fault, an operator's stop)
  double release_lift_m = 0.0;
  [[nodiscard]] bool neutral() const {
    return friction_scale == 1.0 && force_scale == 1.0 && speed_scale == 1.0 && offset_x_m == 0.0 &&
           offset_y_m == 0.0 && angle_rad == 0.0 && depth_m == 0.0 && release_lift_m == 0.0;
  }
};

// One of `count` deterministic slices of a run's jobs (index 1 .. count): job j belongs
// to slice j mod count + 1, so every slice mixes objects, controllers and sigmas.
struct RunShard {
  int index = 1;
  int count = 1;
  [[nodiscard]] bool has(std::int64_t job) const { return job % count == index - 1; }
};

struct RunOptions {
  std::filesystem::path out_dir;  // empty: results only printed
  std::optional<std::uint64_t> seed;
  std::optional<std::int64_t> trials;  // attempts per object (runs for clutter)
  int threads = 0;                     // parallel attempts; 0: one per core
  std::vector<std::string> objects;    // restrict the object set to these names
  EvidenceRecording evidence = EvidenceRecording::failed;
  // Replays: run only this job (as planned for the whole run), its attempt
  // `what_if_attempt` changed by `what_if`, and stop the job after that attempt.
  std::optional<std::int64_t> only_job;
  int what_if_attempt = 0;
  WhatIf what_if;
  // Real rigs (a scenario without a world): the operator confirms each placement on
  // `operator_in` (null: standard input), prompted on `operator_out` (null: standard
  // error), and with `ask_operator` (--operator) also says each attempt's outcome.
  // Runs whose attempts this run would repeat exactly (the static runs, for kinematic
  // error's sigma = 0): their records are taken where rig, settings and seeds match.
  std::vector<std::filesystem::path> baseline_runs;
  // Run only this slice of the jobs (`--shard I/N`); `ggtwin merge` joins the slices.
  std::optional<RunShard> shard;
  std::istream* operator_in = nullptr;
  std::ostream* operator_out = nullptr;
  bool ask_operator = false;
};

struct RunContext {
  const Scenario& scenario;
  const PluginRegistry& registry;
  const RunOptions& options;
  std::uint64_t seed;
  std::ostream& out;  // human-readable progress
};

class Protocol {
 public:
  virtual ~Protocol();
  // Reads its parameters; unknown keys are refused after this returns.
  virtual void configure(const Params& params) = 0;
  // The same with the scenario and the command line, for protocols whose settings
  // depend on them (object lists, --trials); by default the one above.
  virtual void configure_for_run(const Params& params, const Scenario& /*scenario*/,
                                 const RunOptions& /*options*/) {
    configure(params);
  }
  // Runs; returns the process exit code (0 success).
  virtual int run(RunContext& context) = 0;
};

using ProtocolFactory = std::function<std::unique_ptr<Protocol>()>;
std::map<std::string, ProtocolFactory>& protocol_factories();
// Runs a validated scenario. Throws ConfigError for an unknown protocol.
int run_scenario(const Scenario& scenario, const PluginRegistry& registry,
                 const RunOptions& options, std::ostream& out);

}  // namespace ggtwin
