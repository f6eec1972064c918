// `ggtwin merge OUT SHARD_DIR...`: the folders of one run's shards (`ggtwin run ...
// --shard I/N`) joined into the run one machine would have written: trials.jsonl in
// job order, the decision frames and evidence, run.json without the shard, and
// summary.json summed anew (equal outside its timing: wall_time_s, threads,
// attempt_wall_s_total, detect_ms_total). A suite's shard folders merge member by member.
#pragma once

#include <cstdint>
#include <filesystem>
#include <ostream>
#include <vector>

namespace ggtwin::cli {

struct MergeResult {
  std::size_t shards = 0, jobs = 0, attempts = 0, successes = 0;
};

// How far a shard folder has got: its complete jobs against the jobs of its slice
// (0 of 0 where the folder has no run.json yet).
struct ShardProgress {
  std::int64_t done = 0, expected = 0;
  bool started = false;     // run.json is there (of a suite: of some member)
  bool all_started = true;  // of a suite: every member's
  [[nodiscard]] bool complete() const { return started && all_started && done == expected; }
};
// Of a run's shard folder, or of a suite's (its members summed).
ShardProgress shard_progress(const std::filesystem::path& shard_dir);

// Refuses (InputError, naming the shard) shards of different runs, a shard missing or
// given twice, a shard whose jobs are not all complete, and an OUT that already holds
// a run. Writes every file atomically.
MergeResult merge_shards(const std::filesystem::path& out,
                         const std::vector<std::filesystem::path>& shard_dirs);

// The same for suite folders (each with suite.json): every member merged into
// OUT/<member>/, and OUT/suite.json.
void merge_suite_shards(const std::filesystem::path& out,
                        const std::vector<std::filesystem::path>& shard_dirs, std::ostream& log);

}  // namespace ggtwin::cli
