// `ggtwin analyze` rule by rule: a run folder written by hand, one failed attempt per
// rule, each with evidence that shows exactly one thing going wrong at a known moment
// (a push before closing, one finger at the lift, a slide, a drop, a deep contact, a
// grip too weak for the mass, nothing wrong at all), gets that class and moment.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli_process.h"
#include "test_paths.h"

namespace ggtwin::test {
namespace {

using Json = nlohmann::json;

// The stages of every hand-written attempt (attempt time, s).
constexpr double kClose_s = 1.0, kLift_s = 1.8, kDone_s = 3.0, kPeriod_s = 0.01;

// One cycle's values, before a case changes them: the fingers close on the block at
// 1.0 s with 20 N each and lift it 100 mm/s from 1.8 s; nothing slips.
struct Cycle {
  double t = 0, tool_z = 0.05, width = 0.07, left_n = 0, right_n = 0, slip_m = 0;
  int left_points = 0, right_points = 0;
  double focus_x = 0.45, focus_y = 0.0, focus_z = 0.02, tilt = 0, penetration_m = 0;
};

Cycle nominal(double t) {
  Cycle c;
  c.t = t;
  if (t >= kClose_s) {
    c.width = std::max(0.04, 0.07 - 0.1 * (t - kClose_s));
    if (c.width <= 0.04) c.left_n = c.right_n = 20.0, c.left_points = c.right_points = 2;
  }
  if (t >= kLift_s) {
    c.tool_z += 0.1 * (t - kLift_s);
    c.focus_z += 0.1 * (t - kLift_s);
  }
  return c;
}

Json evidence(const std::function<void(Cycle&)>& change, double mass_kg) {
  Json s = Json::object();
  const int n = static_cast<int>(std::lround(kDone_s / kPeriod_s));
  for (int i = 0; i <= n; ++i) {
    const double t = i * kPeriod_s;
    Cycle c = nominal(t);
    change(c);
    s["t_s"].push_back(c.t);
    s["tool_xyz_m"].push_back({0.45, 0.0, c.tool_z});
    s["width_m"].push_back(c.width);
    s["left_force_n"].push_back(c.left_n);
    s["right_force_n"].push_back(c.right_n);
    s["left_points"].push_back(c.left_points);
    s["right_points"].push_back(c.right_points);
    s["left_object"].push_back(c.left_points > 0 ? 1 : -1);
    s["right_object"].push_back(c.right_points > 0 ? 1 : -1);
    s["fingers_table_points"].push_back(0);
    s["penetration_m"].push_back(c.penetration_m);
    s["penetration_with"].push_back(c.penetration_m > 0 ? "finger" : "");
    s["focus_object"].push_back(1);
    s["focus_xyz_m"].push_back({c.focus_x, c.focus_y, c.focus_z});
    s["focus_tilt_rad"].push_back(c.tilt);
    s["focus_speed_mps"].push_back(0.0);
    s["slip_m"].push_back(t >= kLift_s ? Json(c.slip_m) : Json(nullptr));
    s["slip_rad"].push_back(t >= kLift_s ? Json(0.0) : Json(nullptr));
  }
  return {{"cycles", s["t_s"].size()},
          {"finger_friction", 1.0},
          {"objects", {{{"id", 1}, {"name", "block"}, {"mass_kg", mass_kg}, {"friction", 0.9}}}},
          {"stages",
           {{{"t_s", 0.0}, {"stage", "approach"}},
            {{"t_s", kClose_s}, {"stage", "close"}},
            {{"t_s", kLift_s}, {"stage", "lift"}},
            {{"t_s", kDone_s}, {"stage", "done"}}}},
          {"series", s}};
}

struct RuleCase {
  std::string cls;
  double t_s;  // the decisive moment the rule must name
  std::function<void(Cycle&)> change;
  double mass_kg = 0.08;
};

TEST(FailureRules, EachRuleNamesItsClassAndMoment) {
  const std::vector<RuleCase> cases = {
      {"pushed_or_tipped", 0.5,
       [](Cycle& c) {
         if (c.t >= 0.5) c.focus_x += 0.02;  // shoved 20 mm before the fingers close
       }},
      {"pushed_or_tipped", 0.6,
       [](Cycle& c) {
         if (c.t >= 0.6) c.tilt = 0.4;  // tipped 23 degrees
       }},
      {"approach_collision", 0.9,
       [](Cycle& c) {
         if (c.t >= 0.9 && c.t < kClose_s) c.left_points = 1;  // lands on it, does not move it
       }},
      {"one_finger", kLift_s,
       [](Cycle& c) {
         c.right_points = 0;
         c.right_n = 0;
       }},
      {"no_contact", kLift_s,
       [](Cycle& c) {
         c.left_points = c.right_points = 0;
         c.left_n = c.right_n = 0;
       }},
      {"solver_artefact", 1.5,
       [](Cycle& c) {
         if (c.t >= 1.5 && c.t < 1.6) c.penetration_m = 0.004;
       }},
      {"slip_in_lift", 2.4,
       [](Cycle& c) {
         if (c.t >= 2.4 - 1e-9) c.slip_m = 0.012;  // slides 12 mm at 2.4 s
       }},
      {"dropped", 2.3,
       [](Cycle& c) {
         if (c.t >= 2.3) c.left_points = c.right_points = 0, c.left_n = c.right_n = 0;
       }},
      {"weak_grip", kLift_s, [](Cycle&) {}, 4.0},  // 2 * 0.9 * 20 N / (4 kg * g) = 0.92
      {"unexplained", -1.0, [](Cycle&) {}},
  };
  const auto dir = scratch_dir("failure_rules") / "run";
  std::filesystem::create_directories(dir / "evidence");
  {
    std::ofstream trials(dir / "trials.jsonl");
    for (std::size_t k = 0; k < cases.size(); ++k) {
      const std::string file = "evidence/job" + std::to_string(k) + "_0.json";
      std::ofstream(dir / file) << evidence(cases[k].change, cases[k].mass_kg).dump();
      const Json site = {
          {"opening_m", 0.07},        {"finger_width_m", 0.022}, {"rays", 432},
          {"object", "block"},        {"object_fraction", 0.5},  {"along_extent_m", 0.04},
          {"across_extent_m", 0.024}, {"along_offset_m", 0.0},   {"nearest_object_m", 0.0},
          {"nearest_object", "block"}};
      trials << Json{{"job", k},
                     {"attempt_in_run", 0},
                     {"object", "block"},
                     {"controller", "open_loop"},
                     {"success", false},
                     {"outcome", "object touches the table"},
                     {"grasp", {{"position_m", {0.45, 0.0, 0.02}}, {"frame_time_s", 0.01}}},
                     {"grasp_site", site},
                     {"fcl_approach", {{"collides", false}}},
                     {"evidence_file", file}}
                    .dump()
             << "\n";
    }
  }
  const ProcessResult r = run_ggtwin("analyze " + dir.string() + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const Json a = Json::parse(r.output.substr(r.output.find('{')));
  ASSERT_EQ(a["attempts_analysed"].size(), cases.size()) << a;
  for (std::size_t k = 0; k < cases.size(); ++k) {
    const Json& v = a["attempts_analysed"][k];
    EXPECT_EQ(v["class"], cases[k].cls) << v;
    if (cases[k].t_s >= 0) {
      ASSERT_TRUE(v["t_s"].is_number()) << v;
      EXPECT_NEAR(v["t_s"].get<double>(), cases[k].t_s, 0.011) << v;
    }
  }
  // The table counts them; one unexplained attempt in ten.
  EXPECT_NEAR(a["unexplained_share"].get<double>(), 0.1, 1e-9);
}

}  // namespace
}  // namespace ggtwin::test
