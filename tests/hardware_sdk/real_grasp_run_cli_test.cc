// A grasp experiment on the real-rig plugins (the vendor libraries being the stand-ins):
// the operator's answers scripted on standard input, the record the twin's, the run
// resumed after the operator's input ends, and `ggtwin compare` pairing it with a twin
// run of the same protocol, object set and seed.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "cli_process.h"
#include "ggtwin/npy.h"
#include "real_run_support.h"
#include "test_paths.h"

namespace ggtwin {
namespace {

using Json = nlohmann::json;

std::vector<Json> read_records(const std::filesystem::path& file) {
  std::vector<Json> out;
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);) out.push_back(Json::parse(line));
  return out;
}

class RealGraspRun : public ::testing::Test {
 protected:
  void SetUp() override {
    // A folder per test: ctest runs them side by side.
    const std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    setenv("FAKE_RS2_DEPTH_DIR", test::write_block_frames(name + "_frames").c_str(), 1);
    // Something between the fingers at the first close, nothing at the second.
    setenv("FAKE_KINOVA_HOLD_UNITS", "3000", 1);
    setenv("FAKE_KINOVA_HOLD_PATTERN", "10", 1);
  }
  void TearDown() override {
    for (const char* v :
         {"FAKE_RS2_DEPTH_DIR", "FAKE_KINOVA_HOLD_UNITS", "FAKE_KINOVA_HOLD_PATTERN"})
      unsetenv(v);
  }
  static std::filesystem::path answers(const std::filesystem::path& dir, const std::string& text) {
    const auto file = dir / "answers.txt";
    std::ofstream(file) << text;
    return file;
  }
};

TEST_F(RealGraspRun, WritesTheTwinsRecordsTheOperatorsWordWinsAndCompareAndLabelUseThem) {
  const auto dir = test::scratch_dir("real_grasp_run");
  const auto scenario = test::write_real_scenario(dir);
  // Enter: the empty gripper may close; mug placed; "dropped" where the gripper holds
  // something, a note; Enter: taken from the fingers; mug placed again; Enter keeps
  // the gripper's "missed"; no note.
  const auto script = answers(dir, "\n\nd\nslipped out at the top\n\n\n\n\n");
  const auto real = dir / "real";
  const auto r = test::run_ggtwin("run " + scenario.string() + " --out " + real.string() +
                                  " --operator < " + script.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::vector<Json> recs = read_records(real / "trials.jsonl");
  ASSERT_EQ(recs.size(), 2u) << r.output;
  for (std::size_t i = 0; i < recs.size(); ++i) {
    const Json& rec = recs[i];
    EXPECT_EQ(rec["protocol"], "static");
    EXPECT_EQ(rec["object"], "mug");
    EXPECT_EQ(rec["object_set"], "household");
    EXPECT_EQ(rec["controller"], "open_loop");
    EXPECT_EQ(rec["attempt"].get<int>(), static_cast<int>(i));
    EXPECT_EQ(rec["job"].get<int>(), static_cast<int>(i));
    EXPECT_EQ(rec["rig"], "real");
    EXPECT_EQ(rec["outcome_source"], "operator");
    ASSERT_TRUE(rec["grasp"].is_object()) << rec.dump();
    EXPECT_TRUE(rec["grasp"].contains("position_m"));
    EXPECT_TRUE(rec["grasp"].contains("pixel"));
    EXPECT_GE(rec["trace"]["phases"].size(), 3u) << rec.dump();
    EXPECT_GT(rec["timing"]["attempt_wall_s"].get<double>(), 0.0);
    // The decision frame is kept for every attempt, as the camera gave it.
    ASSERT_TRUE(rec.contains("frame_file")) << rec.dump();
    const NpyArray frame = read_npy(real / rec["frame_file"].get<std::string>());
    EXPECT_EQ(frame.shape, (std::vector<std::int64_t>{480, 640}));
  }
  // The gripper felt the mug the first time; the operator saw it fall and wins.
  EXPECT_EQ(recs[0]["gripper_check"]["outcome"], "held") << recs[0].dump();
  EXPECT_TRUE(recs[0]["gripper_check"]["holds"].get<bool>());
  EXPECT_EQ(recs[0]["operator"]["outcome"], "dropped");
  EXPECT_EQ(recs[0]["operator"]["note"], "slipped out at the top");
  EXPECT_EQ(recs[0]["outcome"], "dropped");
  EXPECT_FALSE(recs[0]["success"].get<bool>());
  EXPECT_EQ(recs[1]["gripper_check"]["outcome"], "missed") << recs[1].dump();
  EXPECT_EQ(recs[1]["outcome"], "missed");
  EXPECT_LT(recs[0]["gripper_check"]["closed_empty_width_m"].get<double>() + 0.004,
            recs[0]["gripper_check"]["width_m"].get<double>());

  // Without physics, analyze explains a real failure by the operator's word and note.
  const auto a = test::run_ggtwin("analyze " + real.string() + " --json");
  ASSERT_EQ(a.exit_code, 0) << a.output;
  const Json analysis = Json::parse(a.output.substr(a.output.find('{')));
  std::map<int, Json> verdicts;
  for (const Json& v : analysis["attempts_analysed"]) verdicts[v["job"].get<int>()] = v;
  ASSERT_EQ(verdicts.size(), 2u) << a.output;
  EXPECT_EQ(verdicts[0]["class"], "dropped");
  EXPECT_NE(verdicts[0]["detail"].get<std::string>().find("slipped out at the top"),
            std::string::npos);
  EXPECT_EQ(verdicts[1]["class"], "no_contact");

  // Relabelled afterwards: the first attempt held after all; the summary follows.
  const auto relabel = answers(dir, "h\nheld on a second look\n\n\n");
  const auto l = test::run_ggtwin("label " + real.string() + " --all < " + relabel.string());
  ASSERT_EQ(l.exit_code, 0) << l.output;
  const std::vector<Json> labelled = read_records(real / "trials.jsonl");
  ASSERT_EQ(labelled.size(), 2u);
  EXPECT_EQ(labelled[0]["outcome"], "held");
  EXPECT_TRUE(labelled[0]["success"].get<bool>());
  EXPECT_EQ(labelled[0]["gripper_check"]["outcome"], "held");
  EXPECT_EQ(labelled[1]["outcome"], "missed");  // Enter kept it
  std::ifstream summary_in(real / "summary.json");
  const Json summary = Json::parse(summary_in);
  EXPECT_EQ(summary["successes"].get<int>(), 1);
  EXPECT_EQ(summary["trials"].get<int>(), 2);

  // The twin's run of the same protocol, objects and seed pairs attempt by attempt.
  const auto twin = dir / "twin";
  const auto t =
      test::run_ggtwin("run " +
                       (std::filesystem::path(GGTWIN_TEST_SOURCE_DIR).parent_path() /
                        "apps/scenarios/static_household.yaml")
                           .string() +
                       " --objects mug --trials 2 --seed 1 --threads 2 --out " + twin.string());
  ASSERT_EQ(t.exit_code, 0) << t.output;
  const auto c = test::run_ggtwin("compare " + twin.string() + " " + real.string() + " --json");
  ASSERT_EQ(c.exit_code, 0) << c.output;
  const Json cmp = Json::parse(c.output.substr(c.output.find('{')));
  EXPECT_EQ(cmp["pairs"].get<int>(), 2) << c.output;
  std::int64_t real_outcomes = 0;
  for (const auto& [twin_outcome, row] : cmp["outcomes"].items())
    for (const auto& [b, n] : row.items()) {
      EXPECT_TRUE(b == "held" || b == "missed") << b;
      real_outcomes += n.get<std::int64_t>();
    }
  EXPECT_EQ(real_outcomes, 2);
  // A twin run has no operator to ask.
  EXPECT_EQ(test::run_ggtwin("label " + twin.string()).exit_code, 2);
}

TEST_F(RealGraspRun, ARunStoppedWhenTheOperatorsInputEndsResumesWithNoAttemptLostOrRepeated) {
  const auto dir = test::scratch_dir("real_grasp_resume");
  const auto scenario = test::write_real_scenario(dir);
  const auto out = dir / "out";
  // The first attempt's placement confirmed, then the input ends at "take the mug".
  const auto first = test::run_ggtwin("run " + scenario.string() + " --out " + out.string() +
                                      " < " + answers(dir, "\n\n").string());
  EXPECT_EQ(first.exit_code, 2) << first.output;
  EXPECT_NE(first.output.find("the operator's input ended"), std::string::npos) << first.output;
  std::vector<Json> recs = read_records(out / "trials.jsonl");
  ASSERT_EQ(recs.size(), 1u) << first.output;
  EXPECT_EQ(recs[0]["outcome_source"], "gripper");
  EXPECT_EQ(recs[0]["outcome"], "held");
  // Resumed (the stand-in restarts with nothing to hold): the gripper measured again,
  // the second attempt only.
  setenv("FAKE_KINOVA_HOLD_PATTERN", "0", 1);
  const auto second = test::run_ggtwin("run " + scenario.string() + " --out " + out.string() +
                                       " < " + answers(dir, "\n\n").string());
  ASSERT_EQ(second.exit_code, 0) << second.output;
  EXPECT_NE(second.output.find("1 already done, resuming"), std::string::npos) << second.output;
  recs = read_records(out / "trials.jsonl");
  ASSERT_EQ(recs.size(), 2u);
  std::set<int> jobs;
  for (const Json& r : recs) jobs.insert(r["job"].get<int>());
  EXPECT_EQ(jobs, (std::set<int>{0, 1}));
  EXPECT_EQ(recs[1]["outcome"], "missed");
}

}  // namespace
}  // namespace ggtwin
