// A run split into shards (`ggtwin run --shard I/N`) and joined (`ggtwin merge`) is the
// run one machine makes, outside timing; merge refuses a missing, doubled or
// incomplete shard by name. A local campaign (`ggtwin campaign submit --local J`) runs
// the shards and merges them, and `resubmit` reruns a lost shard; a suite's campaign
// (with a member taking its baseline from another) merges member by member.
#include <gtest/gtest.h>

#include <fstream>

#include "protocol_test_support.h"

namespace ggtwin::test {
namespace {

using Json = nlohmann::json;

// summary.json without what depends on the machine and the split.
Json summary_without_timing(const std::filesystem::path& dir) {
  std::ifstream in(dir / "summary.json");
  Json s = Json::parse(in);
  for (const char* k : {"wall_time_s", "threads", "attempt_wall_s_total", "detect_ms_total"})
    s.erase(k);
  return s;
}

std::filesystem::path sharded_scenario(const std::string& name) {
  return write_scenario(name, blocks_scenario("static", "[open_loop, closed_loop]", 2));
}

TEST(ShardedRuns, ThreeShardsMergedEqualTheRunOnOneMachine) {
  const auto scenario = sharded_scenario("sharded_three");
  const auto dir = scenario.parent_path();
  ASSERT_EQ(run_ggtwin("run " + scenario.string() + " --out " + (dir / "whole").string()).exit_code,
            0);
  std::string shards;
  for (int i = 1; i <= 3; ++i) {
    const auto out = dir / ("shard" + std::to_string(i));
    const auto r = run_ggtwin("run " + scenario.string() + " --shard " + std::to_string(i) +
                              "/3 --threads 1 --out " + out.string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("shard " + std::to_string(i) + "/3"), std::string::npos) << r.output;
    shards += " " + out.string();
    // Job j is in shard j mod 3 + 1.
    for (const Json& t : read_trials(out)) EXPECT_EQ(t["job"].get<int>() % 3, i - 1);
  }
  const auto m = run_ggtwin("merge " + (dir / "merged").string() + shards);
  ASSERT_EQ(m.exit_code, 0) << m.output;
  EXPECT_EQ(trials_without_timing(dir / "merged"), trials_without_timing(dir / "whole"));
  EXPECT_EQ(summary_without_timing(dir / "merged"), summary_without_timing(dir / "whole"));
  for (const Json& t : read_trials(dir / "merged")) {
    if (t.contains("frame_file")) {
      EXPECT_TRUE(std::filesystem::exists(dir / "merged" / t["frame_file"].get<std::string>()));
    }
  }
  // The merged folder is a run like any: report reads it.
  EXPECT_EQ(run_ggtwin("report " + (dir / "merged").string()).exit_code, 0);
}

TEST(ShardedRuns, MergeRefusesAMissingDoubledOrIncompleteShardByName) {
  const auto scenario = sharded_scenario("sharded_refusals");
  const auto dir = scenario.parent_path();
  for (int i = 1; i <= 2; ++i)
    ASSERT_EQ(run_ggtwin("run " + scenario.string() + " --shard " + std::to_string(i) +
                         "/2 --out " + (dir / ("s" + std::to_string(i))).string())
                  .exit_code,
              0);
  const std::string s1 = (dir / "s1").string(), s2 = (dir / "s2").string();
  auto r = run_ggtwin("merge " + (dir / "m1").string() + " " + s1);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("shard 2/2 is missing"), std::string::npos) << r.output;
  r = run_ggtwin("merge " + (dir / "m2").string() + " " + s1 + " " + s1);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("shard 1/2 is given twice"), std::string::npos) << r.output;
  // A shard killed before its last job: the job is not in its trials.
  std::vector<std::string> lines;
  {
    std::ifstream in(dir / "s2" / "trials.jsonl");
    for (std::string l; std::getline(in, l);) lines.push_back(l);
  }
  ASSERT_GE(lines.size(), 2u);
  {
    std::ofstream out(dir / "s2" / "trials.jsonl");
    for (std::size_t i = 0; i + 1 < lines.size(); ++i) out << lines[i] << "\n";
  }
  r = run_ggtwin("merge " + (dir / "m3").string() + " " + s1 + " " + s2);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("shard 2/2 (" + s2 + ") is incomplete"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "m3" / "trials.jsonl"));
  // Resumed, the shard completes and the merge goes through.
  ASSERT_EQ(run_ggtwin("run " + scenario.string() + " --shard 2/2 --out " + s2).exit_code, 0);
  EXPECT_EQ(run_ggtwin("merge " + (dir / "m4").string() + " " + s1 + " " + s2).exit_code, 0);
  EXPECT_EQ(run_ggtwin("merge " + (dir / "m4").string() + " " + s1 + " " + s2).exit_code, 2)
      << "an OUT holding a run is not overwritten";
  for (const char* bad : {"0/2", "3/2", "1/0", "a/b", "1/2x"})
    EXPECT_EQ(run_ggtwin("run " + scenario.string() + " --shard " + bad).exit_code, 2) << bad;
}

TEST(ShardedRuns, ALocalCampaignRunsMergesAndResubmitsALostShard) {
  const auto scenario = sharded_scenario("campaign_local");
  const auto dir = scenario.parent_path();
  ASSERT_EQ(run_ggtwin("run " + scenario.string() + " --out " + (dir / "whole").string()).exit_code,
            0);
  const auto c = dir / "campaign";
  auto r = run_ggtwin("campaign submit " + scenario.string() + " --out " + c.string() +
                      " --local 2 --tasks 3");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(trials_without_timing(c / "merged"), trials_without_timing(dir / "whole"));
  r = run_ggtwin("campaign status " + c.string());
  EXPECT_NE(r.output.find("3 shards: 3 done; merged"), std::string::npos) << r.output;
  // A shard lost (its folder gone) and the merge with it: resubmit runs it and merges.
  std::filesystem::remove_all(c / "shards" / "2");
  std::filesystem::remove_all(c / "merged");
  r = run_ggtwin("campaign status " + c.string());
  EXPECT_NE(r.output.find("not started"), std::string::npos) << r.output;
  r = run_ggtwin("campaign resubmit " + c.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("shard 2/3 done"), std::string::npos) << r.output;
  EXPECT_EQ(trials_without_timing(c / "merged"), trials_without_timing(dir / "whole"));
  EXPECT_EQ(
      run_ggtwin("campaign submit " + scenario.string() + " --out " + c.string() + " --local 1")
          .exit_code,
      2)
      << "a folder holding a campaign is not reused";
}

TEST(ShardedRuns, ASuiteCampaignWithABaselineMemberMergesToTheOneMachineSuite) {
  const auto st = write_scenario("campaign_suite", blocks_scenario("static", "[open_loop]", 2));
  const auto dir = st.parent_path();
  std::ofstream(dir / "ke.yaml") << blocks_scenario("kinematic_error", "[open_loop]", 2,
                                                    "  sigmas: [0, 0.1]\n");
  std::ofstream(dir / "suite.yaml")
      << "name: two\nsuite:\n  - {scenario: scenario.yaml, name: st}\n"
         "  - {scenario: ke.yaml, name: ke, baseline: [st]}\n";
  const auto suite = (dir / "suite.yaml").string();
  auto r = run_ggtwin("run " + suite + " --out " + (dir / "whole").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto c = dir / "campaign";
  r = run_ggtwin("campaign submit " + suite + " --out " + c.string() + " --local 2 --tasks 3");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* member : {"st", "ke"}) {
    SCOPED_TRACE(member);
    EXPECT_EQ(trials_without_timing(c / "merged" / member),
              trials_without_timing(dir / "whole" / member));
    EXPECT_EQ(summary_without_timing(c / "merged" / member),
              summary_without_timing(dir / "whole" / member));
  }
  EXPECT_TRUE(std::filesystem::exists(c / "merged" / "suite.json"));
  r = run_ggtwin("campaign status " + c.string());
  EXPECT_NE(r.output.find("3 shards: 3 done; merged"), std::string::npos) << r.output;
  EXPECT_EQ(run_ggtwin("report " + (c / "merged").string()).exit_code, 0);
}

}  // namespace
}  // namespace ggtwin::test
