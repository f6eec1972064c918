// A run's DIR/trials.jsonl as JSON records, for the commands that read finished runs
// (report, compare).
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

#include "ggtwin/depth_image.h"
#include "ggtwin/grasp.h"

namespace ggtwin::cli {

// Every record in file order; a torn last line (a killed run) is dropped. A missing
// file, a line that is not JSON elsewhere, or no record at all is an InputError.
std::vector<nlohmann::json> read_trial_records(const std::filesystem::path& trials_jsonl);

// The depth frame a failed attempt decided on (its "frame_file" under `run_dir`), or
// nullopt where none was kept; and the grasp it chose, in that frame's pixels.
std::optional<DepthImage> read_decision_frame(const std::filesystem::path& run_dir,
                                              const nlohmann::json& record);
std::optional<ImageGrasp> decision_grasp_px(const nlohmann::json& record);

// The attempt's per-cycle evidence (its "evidence_file" under `run_dir`), or null
// where none was kept; a file that is not evidence is an InputError naming it.
nlohmann::json read_evidence(const std::filesystem::path& run_dir, const nlohmann::json& record);

// The depth frames the detector was given in the attempt, at most 160 px wide
// (decision_frames.h): from a real run's "decision_frames_file", else from the twin's
// evidence; null where neither was kept. A file that is neither is an InputError.
nlohmann::json read_attempt_frames(const std::filesystem::path& run_dir,
                                   const nlohmann::json& record);

// "jobJ_K": a record's name in file names and page anchors.
std::string attempt_key(const nlohmann::json& record);

}  // namespace ggtwin::cli
