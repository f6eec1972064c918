// A campaign on a real Slurm (slurm_cluster.h): static_household at one attempt per
// object and controller as 4 shards, a job array split under the cluster's MaxArraySize
// (3), one task cancelled mid-run, `campaign status` naming it
// failed, `campaign resubmit` running it again (resuming its shard) and a new merge job;
// the merged run equals the one-machine run outside timing.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "protocol_test_support.h"
#include "slurm_cluster.h"
#include "support/skip_in_ci.h"

namespace ggtwin::test {
namespace {

using Json = nlohmann::json;

std::int64_t complete_jobs_in(const std::filesystem::path& shard) {
  std::ifstream in(shard / "trials.jsonl");
  std::int64_t n = 0;
  for (std::string l; std::getline(in, l);) n += Json::parse(l, nullptr, false).is_object();
  return n;
}

TEST(SlurmCampaign, AnArrayRunsACancelledShardIsResubmittedAndTheMergeEqualsOneMachine) {
  if (!SlurmCluster::available()) {
    GGTWIN_SKIP_MISSING_TOOL(
        "Slurm is not installed (scripts/setup-debian.sh installs slurm-wlm and munge)");
  }
  const std::filesystem::path scenario =
      std::filesystem::path(GGTWIN_SOURCE_DIR) / "apps" / "scenarios" / "static_household.yaml";
  const auto dir = scratch_dir("slurm_campaign");
  SlurmCluster cluster(dir / "cluster", 3);
  ASSERT_TRUE(cluster.error().empty()) << cluster.error();
  ASSERT_EQ(run_ggtwin("run " + scenario.string() + " --trials 1 --threads 2 --out " +
                       (dir / "whole").string())
                .exit_code,
            0);

  const auto c = dir / "campaign";
  auto r = run_ggtwin("campaign submit " + scenario.string() + " --out " + c.string() +
                      " --slurm --tasks 4 --trials 1");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream manifest_in(c / "campaign.json");
  const Json manifest = Json::parse(manifest_in);
  ASSERT_EQ(manifest["arrays"].size(), 2u) << "4 tasks under MaxArraySize 3: two arrays";
  EXPECT_EQ(manifest["arrays"][0]["shards"], Json::array({1, 2, 3}));
  EXPECT_EQ(manifest["arrays"][1]["shards"], Json::array({4}));

  // Cancel the first task seen running once its shard has one job done (of six).
  std::string cancelled;
  int cancelled_shard = 0;
  const bool caught = SlurmCluster::wait_for(
      [&] {
        std::istringstream q(shell_output("squeue -h -r -t RUNNING -o %i"));
        for (std::string id; q >> id;) {
          const auto us = id.find('_');
          if (us == std::string::npos) continue;
          const std::string job = id.substr(0, us);
          const int task = std::stoi(id.substr(us + 1));
          for (const Json& a : manifest["arrays"])
            if (a["job_id"].get<std::string>() == job) {
              const int shard = a["shards"][static_cast<std::size_t>(task)].get<int>();
              const auto n = complete_jobs_in(c / "shards" / std::to_string(shard));
              if (n >= 1 && n < 6) {
                shell_output("scancel " + id);
                cancelled = id;
                cancelled_shard = shard;
                return true;
              }
            }
        }
        return false;
      },
      90);
  ASSERT_TRUE(caught) << "no task seen running part way; " << shell_output("squeue");
  // Everything else finishes; the merge job, whose arrays did not all succeed, is dropped.
  ASSERT_TRUE(SlurmCluster::wait_for([] { return shell_output("squeue -h").empty(); }, 120))
      << shell_output("squeue");
  EXPECT_FALSE(std::filesystem::exists(c / "merged" / "run.json"));
  r = run_ggtwin("campaign status " + c.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("3 done"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("1 failed"), std::string::npos) << r.output;

  r = run_ggtwin("campaign resubmit " + c.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("shards " + std::to_string(cancelled_shard) + ".." +
                          std::to_string(cancelled_shard)),
            std::string::npos)
      << r.output;
  ASSERT_TRUE(SlurmCluster::wait_for(
      [&] { return std::filesystem::exists(c / "merged" / "run.json"); }, 120))
      << shell_output("squeue") << run_ggtwin("campaign status " + c.string()).output;
  EXPECT_EQ(trials_without_timing(c / "merged"), trials_without_timing(dir / "whole"));
  r = run_ggtwin("campaign status " + c.string());
  EXPECT_NE(r.output.find("4 shards: 4 done; merged"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace ggtwin::test
