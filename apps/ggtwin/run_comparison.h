// Two runs' attempts side by side (`ggtwin compare A B`): paired by protocol, object
// set, object, controller, sigma and attempt index where both have them, as two
// samples where they do not; per controller, object and sigma, with McNemar's or
// Fisher's exact test and Newcombe's interval of the difference; what B did where A
// held, dropped or collided; the detector's grasps in paired attempts; time per stage.
#pragma once

#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

namespace ggtwin::cli {

struct RunRecords {
  std::string label;                   // how the output names the run (its folder)
  std::vector<nlohmann::json> trials;  // its trials.jsonl
};

// What pairs two attempts: the same protocol, object set, object, controller, sigma
// and attempt index.
std::string attempt_pair_key(const nlohmann::json& record);

// The comparison as JSON: {"a": {...}, "b": {...}, "pairs": N, "groups": [...],
// "outcomes": {A outcome: {B outcome: n}}, "detector": {...}, "timing": {...}}.
nlohmann::json compare_runs(const RunRecords& a, const RunRecords& b);

// The comparison as text tables.
void print_comparison(const nlohmann::json& comparison, std::ostream& out);

// One self-contained HTML page of the comparison.
std::string comparison_html(const nlohmann::json& comparison);

// The median (the mean of the middle two for an even count), NaN for none.
double median_or_nan(std::vector<double> values);

}  // namespace ggtwin::cli
