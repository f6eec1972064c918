// The failure-analysis page of `ggtwin analyze --html`: the class table, and per
// failed attempt its class, the evidence (a timeline of finger forces, heights, width
// and slip with the decisive moment marked) and the decision frame with the grasp.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "failure_classes.h"

namespace ggtwin::cli {

struct AnalysedAttempt {
  nlohmann::json record;
  nlohmann::json evidence;  // null where none was kept
  FailureVerdict verdict;
};

// An SVG of the attempt's evidence: three panels over attempt time, stage starts
// dashed, the decisive moment (t_s >= 0) in red.
std::string timeline_svg(const nlohmann::json& evidence, double decisive_t_s);

// Writes `html` and its images (beside it, in <stem>_files/).
void write_analysis_page(const std::filesystem::path& html, const std::filesystem::path& run_dir,
                         const nlohmann::json& summary, const std::vector<AnalysedAttempt>& failed);

}  // namespace ggtwin::cli
