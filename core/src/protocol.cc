#include "ggtwin/protocol.h"

#include "ggtwin/error.h"

namespace ggtwin {

Protocol::~Protocol() = default;

std::map<std::string, ProtocolFactory>& protocol_factories() {
  static std::map<std::string, ProtocolFactory> factories;
  return factories;
}

int run_scenario(const Scenario& scenario, const PluginRegistry& registry,
                 const RunOptions& options, std::ostream& out) {
  auto& factories = protocol_factories();
  auto it = factories.find(scenario.protocol);
  if (it == factories.end()) {
    std::string known;
    for (const auto& [name, f] : factories) known += (known.empty() ? "" : ", ") + name;
    scenario.protocol_params.fail(
        "kind", "unknown protocol '" + scenario.protocol + "' (known: " + known + ")");
  }
  std::unique_ptr<Protocol> protocol = it->second();
  protocol->configure_for_run(scenario.protocol_params, scenario, options);
  scenario.protocol_params.require_all_used();
  RunContext ctx{scenario, registry, options, options.seed.value_or(scenario.seed), out};
  if (!options.out_dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(options.out_dir, ec);
    if (ec)
      throw InputError(options.out_dir.string() + ": cannot create output folder: " + ec.message());
  }
  return protocol->run(ctx);
}

}  // namespace ggtwin
