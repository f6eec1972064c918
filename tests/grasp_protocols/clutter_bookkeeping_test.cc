// The clutter protocol's bookkeeping (paper Sec. VI-C) on the two test blocks dropped
// together: attempts numbered within a run, what was lifted removed and never lifted
// again, and each run ended by exactly one of the paper's reasons, on its last line.
#include <gtest/gtest.h>

#include <set>

#include "protocol_test_support.h"

namespace ggtwin::test {
namespace {

using Json = nlohmann::json;

TEST(ClutterBookkeeping, RunsEndForThePapersReasonsAndLiftedObjectsAreGone) {
  const auto scenario =
      write_scenario("clutter_bookkeeping",
                     blocks_scenario("clutter", "[closed_loop]", 3, "  max_failures_in_row: 2\n"));
  const auto out = scenario.parent_path() / "out";
  // Seed 2: on the machines measured so far, runs that lift both blocks and runs that
  // end on failures in a row; the checks hold for whatever the runs do.
  const auto r =
      run_ggtwin("run " + scenario.string() + " --out " + out.string() + " --threads 2 --seed 2");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::vector<Json> trials = read_trials(out);
  ASSERT_FALSE(trials.empty());

  std::set<std::int64_t> runs_seen;
  std::int64_t run = -1, expected_attempt = 0, failures_in_row = 0;
  std::set<std::string> lifted;
  bool run_open = false;
  for (const Json& t : trials) {
    EXPECT_EQ(t["object"], "clutter") << t;
    EXPECT_EQ(t["object_set"], "blocks") << t;
    if (t["run"].get<std::int64_t>() != run) {
      EXPECT_FALSE(run_open) << "run " << run << " has no run_end";
      run = t["run"].get<std::int64_t>();
      EXPECT_TRUE(runs_seen.insert(run).second) << "run " << run << " comes back";
      expected_attempt = 0;
      failures_in_row = 0;
      lifted.clear();
      run_open = true;
    }
    EXPECT_EQ(t["attempt"].get<std::int64_t>(), expected_attempt++) << t;
    if (t["success"].get<bool>()) {
      failures_in_row = 0;
      const std::string object = t["lift"]["object"].get<std::string>();
      EXPECT_TRUE(lifted.insert(object).second) << object << " lifted twice in run " << run;
    } else {
      ++failures_in_row;
    }
    if (t.contains("run_end")) {
      const std::string end = t["run_end"].get<std::string>();
      if (end == "all objects grasped") {
        EXPECT_EQ(lifted.size(), 2u) << end;
      } else if (end == "2 failures in a row") {
        EXPECT_EQ(failures_in_row, 2) << end;
      } else {
        EXPECT_TRUE(end == "the rest lie outside the workspace" ||
                    end == "attempt limit of the run")
            << end;
      }
      run_open = false;
    } else {
      // A run goes on only while something is left and the failures are fewer than the limit.
      EXPECT_LT(lifted.size(), 2u) << t;
      EXPECT_LT(failures_in_row, 2) << t;
    }
  }
  EXPECT_FALSE(run_open) << "the last run has no run_end";
  EXPECT_EQ(runs_seen, (std::set<std::int64_t>{0, 1, 2}));
}

}  // namespace
}  // namespace ggtwin::test
