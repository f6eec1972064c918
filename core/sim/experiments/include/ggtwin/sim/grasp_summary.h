// What a grasp experiment's trial records add up to: summary.json (totals, and
// breakdowns per object, sigma and controller with 95 % Wilson intervals) and the
// console's Table II-style table.
#pragma once

#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

namespace ggtwin::sim {

struct SummaryInputs {
  std::string scenario;
  std::string protocol;
  std::uint64_t seed = 0;
  double wall_time_s = 0.0;  // of this invocation (a resumed run adds to earlier ones)
  int threads = 1;
};

nlohmann::json summarize_trials(const std::vector<nlohmann::json>& records,
                                const SummaryInputs& in);

// Rows objects (or sigmas, for kinematic error), columns controllers: successes/trials,
// % and the 95 % interval.
void print_trial_table(const nlohmann::json& summary, std::ostream& out);

}  // namespace ggtwin::sim
