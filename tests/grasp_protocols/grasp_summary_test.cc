// summary.json counts what the failed attempts' hints say, by kind, once per attempt.
#include "ggtwin/sim/grasp_summary.h"

#include <gtest/gtest.h>

namespace {

using Json = nlohmann::json;

Json attempt(bool success, const std::string& outcome, const Json& hints) {
  return {{"object", "marker"}, {"controller", "open_loop"}, {"sigma", 0.0},
          {"success", success}, {"outcome", outcome},        {"hints", hints}};
}

TEST(GraspSummary, CountsFailedAttemptsByHintKindOncePerAttempt) {
  const std::vector<Json> records = {
      attempt(false, "no object touches the fingers",
              {"FCL collision on approach: finger_left with marker",
               "FCL collision on approach: palm with marker", "dropped during lift, after 106 mm"}),
      attempt(false, "no object touches the fingers", {"dropped during lift, after 14 mm"}),
      attempt(false, "object slipped in the fingers", Json::array()),
      attempt(true, "held", {"FCL collision on approach: palm with marker"}),
  };
  const Json s = ggtwin::sim::summarize_trials(records, {});
  EXPECT_EQ(s["failure_hints"],
            Json({{"FCL collision on approach", 1}, {"dropped during lift", 2}}));
  EXPECT_EQ(s["failure_outcomes"]["no object touches the fingers"], 2);
  EXPECT_EQ(s["failure_outcomes"]["object slipped in the fingers"], 1);
  EXPECT_EQ(s["successes"], 1);
}

}  // namespace
