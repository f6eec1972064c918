// A suite file: several scenario files run one after the other into one folder, e.g.
// every experiment of the paper (`apps/scenarios/paper.yaml`). Each member runs into
// OUT/<member name>/ as `ggtwin run` would (and resumes the same way); OUT/suite.json
// lists the members, their exit codes and the paper's figure for each of their rows.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "ggtwin/protocol.h"

namespace ggtwin {

struct SuiteMember {
  std::string name;                     // the folder under OUT; the scenario's name by default
  std::filesystem::path scenario_file;  // resolved from the suite file's folder
  double expected_wall_min = 0.0;       // measured on 2 cores at the member's own trials
  std::optional<std::int64_t> trials;   // the scenario's protocol.trials, if it sets one
  // The paper's figure per row of this member's results ("closed_loop",
  // "household/closed_loop/0.15"): as the paper gives it ("109/120" or "73 %").
  std::map<std::string, std::string> paper;
  // Members run before this one whose attempts stand for its identical ones (the
  // kinematic-error experiment's sigma = 0 is the paper's static experiment).
  std::vector<std::string> baseline;
};

struct Suite {
  std::filesystem::path file;
  std::string name;
  std::string description;
  std::vector<SuiteMember> members;
};

// A YAML map with a top-level `suite:` key.
bool is_suite_file(const std::filesystem::path& file);
// Throws ConfigError "file:line:column: ..." (unknown keys, no members, a member file
// that is missing or not a scenario, two members with one name).
Suite load_suite(const std::filesystem::path& file);

// The expected wall time on 2 cores, minutes: each member's measured time scaled by
// trials / its own trials where --trials is given.
double expected_wall_min(const Suite& suite, const RunOptions& options);

// Validates every member (scenario and plugins) before running any, then runs them in
// order into options.out_dir / member.name. Returns the first non-zero exit code, or 0.
int run_suite(const Suite& suite, const PluginRegistry& registry, const RunOptions& options,
              std::ostream& out);

// One row of a suite's results: a member's tally for one controller (for
// kinematic_error: one object set, controller and sigma) beside the paper's figure.
struct SuiteRow {
  std::string experiment;  // the member's name
  std::string row;         // "closed_loop", "household/open_loop/0.15"
  std::int64_t successes = 0, trials = 0;
  double ci95_low = 0.0, ci95_high = 0.0;  // Wilson
  std::string paper;                       // as the suite file gives it; empty: none
  std::optional<double> paper_fraction;
  // The paper's 95 % Wilson interval: from its count, or for a percentage from the
  // row's attempts (the paper ran as many: 10 per object), and whether the twin's rate
  // lies inside it.
  double paper_ci95_low = 0.0, paper_ci95_high = 0.0;
  std::optional<bool> twin_inside_paper;
};
// From OUT/suite.json and each member's summary.json; a member without a summary (not
// run yet, or failed) gives no rows. Throws InputError when OUT holds no suite.
std::vector<SuiteRow> suite_rows(const std::filesystem::path& out_dir);
void print_suite_rows(const std::vector<SuiteRow>& rows, std::ostream& out);

// The paper's figure as a fraction: "109/120" -> 0.908, "73 %" -> 0.73; nullopt if it
// is neither.
std::optional<double> paper_fraction(const std::string& figure);
// The paper's figure as successes of attempts: "109/120" -> (109, 120); "73 %" of
// `attempts` -> (round(0.73 attempts), attempts).
std::optional<std::pair<std::int64_t, std::int64_t>> paper_count(const std::string& figure,
                                                                 std::int64_t attempts);

}  // namespace ggtwin
