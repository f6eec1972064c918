// An experiment protocol (smoke, static, dynamic, clutter, ...): drives a Rig and
// writes its results. Protocols are looked up by the scenario's protocol.kind.
#pragma once

#include <filesystem>
#include <functional>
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

struct RunOptions {
  std::filesystem::path out_dir;  // empty: results only printed
  std::optional<std::uint64_t> seed;
  std::optional<std::int64_t> trials;  // attempts per object (runs for clutter)
  int threads = 0;                     // parallel attempts; 0: one per core
  std::vector<std::string> objects;    // restrict the object set to these names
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
