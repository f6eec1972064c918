// Attempts another run has already made that this run would repeat exactly: the paper's
// kinematic-error experiment states sigma = 0 as "the baseline case", its static
// experiment, and a twin attempt depends only on its seeds and the rig. A baseline run
// is used where its scenario configures the same rig (every role and its parameters,
// each controller variant) and the same attempt settings, and is a static run (objects
// that stay put); then a job at sigma 0 whose object set, object, controller, trial and
// attempt seed match one of its records takes that record instead of running again.
#pragma once

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "ggtwin/scenario.h"
#include "grasp_protocol_config.h"

namespace ggtwin::sim {

class BaselineRuns {
 public:
  // Reads each run folder's run.json, scenario and trials.jsonl. A run that is missing
  // or differs (rig, attempt settings, seed, not static) is left out with the reason
  // printed on `out`.
  BaselineRuns(const std::vector<std::filesystem::path>& dirs, const GraspProtocolConfig& config,
               const Scenario& scenario, std::uint64_t seed, std::ostream& out);

  // The matching baseline record of `job`, adapted to this run (job, protocol,
  // scenario; its decision frame and evidence copied under `out_dir`, where given),
  // with timing.taken_from {"run", "job"} naming where it came from; null where none matches.
  [[nodiscard]] nlohmann::json adopt(const GraspJob& job, const std::string& scenario_name,
                                     const std::filesystem::path& out_dir,
                                     bool keep_evidence) const;
  [[nodiscard]] bool empty() const { return runs_.empty(); }

 private:
  struct Run {
    std::filesystem::path dir;
    std::map<std::string, nlohmann::json> by_key;  // object set/object/controller/trial/seed
  };
  std::vector<Run> runs_;
  const GraspProtocolConfig& config_;
};

// A parameter tree as canonical text (maps in file order, lists in order), for telling
// whether two scenarios configure a role alike.
std::string param_tree_text(const ParamNodePtr& node);

}  // namespace ggtwin::sim
