// `ggtwin campaign submit SCENARIO --out DIR (--slurm [--partition P] [--time T]
// [--max-array M] [--throttle K] | --local J) [--tasks N] [--seed S] [--trials N]
// [--objects LIST] [--threads T]`, `ggtwin campaign status DIR`, `ggtwin campaign
// resubmit DIR`: a run in shards on Slurm or on this machine (campaign.h).
#include <iostream>

#include "campaign.h"
#include "commands.h"
#include "ggtwin/error.h"

namespace ggtwin::cli {

void add_campaign_command(CLI::App& app, Runner& run) {
  auto* cmd = app.add_subcommand("campaign", "A run in shards on Slurm job arrays or locally");
  cmd->require_subcommand(1);
  auto spec = std::make_shared<CampaignSpec>();
  auto scenario = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto local = std::make_shared<int>(0);
  auto* submit = cmd->add_subcommand("submit", "Write the shards' jobs and submit (or run) them");
  submit->add_option("scenario", *scenario, "Scenario or suite file")->required();
  submit->add_option("--out", *out, "The campaign's folder")->required();
  submit->add_flag("--slurm", spec->slurm, "Submit sbatch job arrays and a merge job");
  submit->add_option("--local", *local, "Run J shards at a time on this machine, then merge")
      ->check(CLI::PositiveNumber);
  submit->add_option("--tasks", spec->tasks, "Shards (default 4)")->check(CLI::PositiveNumber);
  submit->add_option("--partition", spec->partition, "Slurm partition");
  submit->add_option("--time", spec->time_limit, "Slurm time limit per task (e.g. 01:00:00)");
  submit
      ->add_option("--max-array", spec->max_array,
                   "Tasks per array (default: the cluster's MaxArraySize)")
      ->check(CLI::PositiveNumber);
  submit->add_option("--throttle", spec->throttle, "Tasks of an array running at once (%K)")
      ->check(CLI::PositiveNumber);
  submit->add_option("--seed", spec->seed, "Override the scenario's seed");
  submit->add_option("--trials", spec->trials, "Attempts per object");
  submit->add_option("--objects", spec->objects, "Comma-separated object names to keep");
  submit->add_option("--threads", spec->threads, "Threads per shard (default 1)")
      ->check(CLI::PositiveNumber);
  submit->callback([&run, spec, scenario, out, local] {
    run = [spec, scenario, out, local] {
      if (spec->slurm == (*local > 0))
        throw InputError("campaign submit: give --slurm or --local J (one of them)");
      if (spec->trials && *spec->trials <= 0) throw InputError("--trials must be positive");
      spec->scenario = *scenario;
      spec->dir = *out;
      spec->local_jobs = *local;
      return campaign_submit(*spec, std::cout);
    };
  });
  auto dir = std::make_shared<std::string>();
  auto* status = cmd->add_subcommand("status", "Each shard's state, and the merge's");
  status->add_option("dir", *dir, "The campaign's folder")->required();
  status->callback([&run, dir] { run = [dir] { return campaign_status(*dir, std::cout); }; });
  auto* resubmit = cmd->add_subcommand("resubmit", "Submit again the shards that failed");
  resubmit->add_option("dir", *dir, "The campaign's folder")->required();
  resubmit->callback([&run, dir] { run = [dir] { return campaign_resubmit(*dir, std::cout); }; });
}

}  // namespace ggtwin::cli
