// `ggtwin campaign`: one run (or suite) as N shards (`ggtwin run ... --shard I/N`), each
// resuming where it stopped, and their merge (`ggtwin merge`). On Slurm: job arrays of
// at most the cluster's MaxArraySize tasks (throttled with %), a merge job that waits
// for them, `status` from squeue and the shard folders, `resubmit` of the failed
// shards. Locally (`--local J`): J shards at a time, then the merge. DIR/campaign.json
// is the manifest; shards go to DIR/shards/I, logs to DIR/logs, the result to DIR/merged.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <ostream>
#include <string>

namespace ggtwin::cli {

struct CampaignSpec {
  std::filesystem::path scenario;  // a scenario or suite file
  std::filesystem::path dir;       // the campaign's folder
  int tasks = 4;                   // shards
  std::optional<std::uint64_t> seed;
  std::optional<std::int64_t> trials;
  std::string objects;  // passed to each shard's run
  int threads = 1;      // per shard
  bool slurm = false;   // else local
  int local_jobs = 1;   // shards run at once locally
  std::string partition, time_limit;
  int max_array = 0;  // tasks per array; 0: the cluster's MaxArraySize
  int throttle = 0;   // tasks of an array running at once; 0: no limit
};

// Writes the manifest and submits (Slurm) or runs and merges (local). Returns the exit code.
int campaign_submit(const CampaignSpec& spec, std::ostream& out);
// Each shard's state (done, running, pending, failed, not started) and the merge's.
int campaign_status(const std::filesystem::path& dir, std::ostream& out);
// Submits (or runs) again the shards that are neither done nor queued, and a merge.
int campaign_resubmit(const std::filesystem::path& dir, std::ostream& out);

}  // namespace ggtwin::cli
