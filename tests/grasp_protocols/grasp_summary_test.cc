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

// The curves of the paper's Fig. 8: success against sigma per object set and controller.
TEST(GraspSummary, TalliesEachObjectSetControllerAndSigma) {
  auto a = [](const std::string& set, const std::string& ctrl, double sigma, bool ok) {
    return Json{{"object", "x"},  {"object_set", set}, {"controller", ctrl},
                {"sigma", sigma}, {"success", ok},     {"outcome", ok ? "held" : "dropped"}};
  };
  const std::vector<Json> records = {
      a("household", "open_loop", 0.15, true),   a("household", "open_loop", 0.15, false),
      a("household", "closed_loop", 0.15, true), a("adversarial", "open_loop", 0.15, false),
      a("adversarial", "open_loop", 0.0, true),  a("adversarial", "closed_loop", 0.15, true),
  };
  const Json s = ggtwin::sim::summarize_trials(records, {});
  const Json& t = s["per_set_controller_sigma"];
  EXPECT_EQ(t["household"]["open_loop"]["0.15"]["trials"], 2);
  EXPECT_EQ(t["household"]["open_loop"]["0.15"]["successes"], 1);
  EXPECT_EQ(t["adversarial"]["open_loop"]["0.15"]["successes"], 0);
  EXPECT_EQ(t["adversarial"]["open_loop"]["0"]["successes"], 1);
  EXPECT_EQ(t["adversarial"]["closed_loop"].size(), 1u);
  // The per-controller tally pools the sets.
  EXPECT_EQ(s["per_controller_sigma"]["open_loop"]["0.15"]["trials"], 3);
}

}  // namespace
