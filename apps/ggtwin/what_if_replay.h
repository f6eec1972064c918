// Replaying one attempt of a finished twin run with one factor changed (`ggtwin
// analyze --what-if`): the run's scenario, seed, trials and objects plan the same jobs,
// only the attempt's job runs, and the change applies to that attempt alone. An
// unchanged replay gives the original record bit for bit outside its timing.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "ggtwin/plugin_registry.h"
#include "ggtwin/protocol.h"
#include "ggtwin/scenario.h"

namespace ggtwin::cli {

struct WhatIfChange {
  std::string spec;  // as written, e.g. "friction=1.5x"
  WhatIf change;
  double size = 0.0;  // how big a change it is (for "the smallest that saves it")
};

// friction=Kx | force=Kx | speed=Kx | offset_mm=DX,DY | angle_deg=D | depth_mm=D |
// release_mm=H | none.
// Anything else is an InputError naming the forms.
WhatIfChange parse_what_if(const std::string& spec);
// The standard set `--what-if auto` tries, smallest first.
std::vector<WhatIfChange> standard_what_ifs();

struct Replay {
  nlohmann::json record;      // the replayed attempt's trial record
  std::filesystem::path dir;  // where the replay's run went (RUN/what_if/...)
};

// What every replay of one run shares, read once: its run.json (the plan's seed,
// trials and objects), its scenario (run.json's, or `scenario_file`) and the plugins.
// A run folder that is itself a replay, a missing scenario or a run.json without the
// plan is an InputError.
class ReplaySource {
 public:
  ReplaySource(const std::filesystem::path& run_dir,
               const std::optional<std::filesystem::path>& scenario_file);
  // Replays the attempt `record` with `change` into RUN/what_if/<attempt>_<spec>/
  // (replaced if there; what_if.json there says what it is). A scenario that no
  // longer plans the same run is an InputError.
  [[nodiscard]] Replay replay(const nlohmann::json& record, const WhatIfChange& change) const;

 private:
  std::filesystem::path run_dir_;
  nlohmann::json run_;
  std::filesystem::path scenario_file_;
  Scenario scenario_;
  PluginRegistry registry_;
  RunOptions plan_;  // seed, trials and objects of the run
};

// The record without what may differ between runs of the same attempt (timing, the
// replay's own keys): equal for a faithful replay.
nlohmann::json replay_comparable(const nlohmann::json& record);

}  // namespace ggtwin::cli
