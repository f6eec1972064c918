// The depth frames of paired attempts side by side, for `ggtwin compare A B --html OUT`
// (a twin run and a real one, say): beside OUT, the folder OUT_pairs/ holds
// pair_view.html with its depth-frame drawing and one pairN.js per pair where either
// attempt kept its frames (a real run's frames/jobJ_K.json, the twin's evidence). The
// pairs are compare_runs' (attempt_pair_key). Works from file://: script tags only.
#pragma once

#include <filesystem>
#include <string>

#include "run_comparison.h"

namespace ggtwin::cli {

// Writes the folder (nothing where no pair kept frames) and returns the comparison
// page's section: each paired attempt, both outcomes, and a link to its pair view.
// A and B's labels name their run folders.
std::string write_paired_frames(const RunRecords& a, const RunRecords& b,
                                const std::filesystem::path& html_file);

}  // namespace ggtwin::cli
