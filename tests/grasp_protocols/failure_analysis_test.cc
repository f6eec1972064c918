// `ggtwin analyze` in the real twin on the test blocks: failures scripted so that
// their cause is known (a held attempt replayed with one factor changed, the gripper
// opened in the lift, a block too heavy for the grip, an object moved after the only
// look, too little time) each get their class, as do the scenes of their own in
// scripted_scenes_test.cc; an unchanged replay is bit-identical, record and evidence;
// the page shows each failure; bad input exits 2.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "protocol_test_support.h"

namespace ggtwin::test {
namespace {

using Json = nlohmann::json;

// One held attempt on each block (job 0: block, job 1: bar), open loop, every
// attempt's evidence kept; a run of its own for each test (ctest runs them in parallel).
class FailureAnalysis : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    const auto scenario =
        write_scenario("analyze_" + name, blocks_scenario("static", "[open_loop]", 1));
    run_dir_ = scenario.parent_path() / "run";
    const auto r = run_ggtwin("run " + scenario.string() + " --out " + run_dir_.string() +
                              " --threads 2 --record all");
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  [[nodiscard]] const std::filesystem::path& run_dir() const { return run_dir_; }
  [[nodiscard]] Json record(int job) const {
    for (const Json& t : read_trials(run_dir_))
      if (t["job"] == job) return t;
    ADD_FAILURE() << "no job " << job;
    return {};
  }
  // The replay of `job` with `what_if`: its first what-if entry.
  [[nodiscard]] Json replay(int job, const std::string& what_if) const {
    const auto r = run_ggtwin("analyze " + run_dir_.string() + " --attempt " + std::to_string(job) +
                              " --what-if " + what_if + " --json");
    EXPECT_EQ(r.exit_code, 0) << r.output;
    const Json j = json_of(r);
    return j.contains("what_if") ? j["what_if"][0] : Json();
  }
  // "offset_mm=DX,DY" for `mm` along (or across) the grasp axis of job's attempt.
  [[nodiscard]] std::string offset(int job, double mm, bool across) const {
    const double a = record(job)["grasp"]["angle_rad"].get<double>();
    const double dx = across ? -std::sin(a) * mm : std::cos(a) * mm;
    const double dy = across ? std::cos(a) * mm : std::sin(a) * mm;
    std::ostringstream s;
    s << "offset_mm=" << dx << "," << dy;
    return s.str();
  }

 private:
  std::filesystem::path run_dir_;
};

TEST_F(FailureAnalysis, TheBaseAttemptsAreHeld) {
  for (int job : {0, 1}) EXPECT_TRUE(record(job)["success"].get<bool>()) << record(job);
}

TEST_F(FailureAnalysis, AnUnchangedReplayIsBitIdenticalInRecordAndEvidence) {
  for (int job : {0, 1}) {
    const Json w = replay(job, "none");
    EXPECT_EQ(w["identical"], true) << w;
    EXPECT_EQ(w["evidence_identical"], true) << w;
    EXPECT_EQ(w["flips"], false) << w;
  }
}

TEST_F(FailureAnalysis, ScriptedFailuresGetTheirClass) {
  struct Case {
    int job;
    std::string what_if, cls;
  };
  const std::vector<Case> cases = {
      {0, "offset_mm=80,0", "perception_miss"},         // the grasp on the bare table
      {0, offset(0, 20, false), "approach_collision"},  // a finger lands on the block
      {1, "angle_deg=90", "too_wide"},                  // across the bar's 90 mm length
      {0, "depth_mm=-60", "no_contact"},                // closing above the block
      {0, "friction=0.02x", "weak_grip"},               // friction 0.018 against 20 N
      // Margin 1.04: enough for the bar's weight, not for the lift's start (0 to 15 cm/s
      // in about 20 ms); it slides 10 mm in the closed fingers, then out of them.
      {1, "friction=0.017x", "slip_in_lift"},
  };
  // A weakened grip slides over 10 mm along the pads before it lets go (slip first, so
  // never dropped: that is release_mm, below); the fingers close independently, so the
  // first to touch pushes a block this light onto the other (one_finger needs a heavy
  // object); a finger landing on a block pushes the tool up, so the descent stops before
  // the block moves (pushed_or_tipped needs a light ball); and force=Kx stops at the
  // 40 N rating (solver_artefact needs a starved solver). Those three are scenes of
  // their own (scripted_scenes_test.cc).
  for (const Case& c : cases) {
    const Json w = replay(c.job, c.what_if);
    EXPECT_EQ(w["success"], false) << c.what_if << ": " << w;
    EXPECT_EQ(w["class"], c.cls) << c.what_if << ": " << w;
  }
  // The weak-grip rule's boundary is the physics': friction x0.03 (margin 1.4) holds
  // where x0.02 (margin 0.9) fails.
  EXPECT_EQ(replay(0, "friction=0.03x")["success"], true);
  // The pads over the block's edge only: some edge grasps still hold (a box's edge is
  // a grip); the first that fails must be off the graspable part.
  Json edge;
  for (double mm : {32.0, -32.0, 34.0, -34.0}) {
    edge = replay(0, offset(0, mm, true));
    if (edge["success"] == false) break;
  }
  EXPECT_EQ(edge["class"], "off_graspable_part") << edge;
}

// The gripper sent open 30 mm into the lift (a premature release): the block, held by
// both pads until then, falls out before it can slide 10 mm in them.
TEST_F(FailureAnalysis, AGripOpenedInTheLiftIsDropped) {
  const Json w = replay(0, "release_mm=30");
  EXPECT_EQ(w["success"], false) << w;
  EXPECT_EQ(w["class"], "dropped") << w;
  const Json a = json_of(run_ggtwin("analyze " + w["replay_dir"].get<std::string>() + " --json"));
  const std::string detail = a["attempts_analysed"][0]["detail"].get<std::string>();
  // Lost at the stated height: the tool rises a few millimetres more while the pads part.
  const int lost_mm = std::stoi(detail.substr(detail.find("after ") + 6));
  EXPECT_GE(lost_mm, 30) << detail;
  EXPECT_LE(lost_mm, 45) << detail;
}

TEST(FailureAnalysisRuns, AHeavyBlockIsAWeakGripThatMoreFrictionOrForceSaves) {
  const auto scenario_dir = scratch_dir("analyze_heavy");
  std::ofstream(scenario_dir / "heavy.yaml") << "set: heavy\ndescription: \"too heavy for 20 N\"\n"
                                                "objects:\n  - name: brick\n    mass_kg: 4.0\n"
                                                "    friction: 0.9\n    parts:\n"
                                                "      - box: {size_m: [0.040, 0.050, 0.035]}\n";
  std::string text = blocks_scenario("static", "[open_loop]", 1);
  text.replace(text.find("[blocks]"), 8, "[heavy]");
  const std::size_t dir_at = text.find("objects_dir: ") + 13;
  text.replace(dir_at, text.find('\n', dir_at) - dir_at, scenario_dir.string());
  const auto scenario = write_scenario("analyze_heavy_scenario", text);
  const auto run = scenario.parent_path() / "run";
  ASSERT_EQ(run_ggtwin("run " + scenario.string() + " --out " + run.string()).exit_code, 0);
  const Json a = json_of(run_ggtwin("analyze " + run.string() + " --json"));
  ASSERT_EQ(a["failed"], 1) << a;
  EXPECT_EQ(a["attempts_analysed"][0]["class"], "weak_grip") << a;
  const Json w =
      json_of(run_ggtwin("analyze " + run.string() + " --attempt 0 --what-if auto --json"));
  EXPECT_EQ(w["smallest_saving_change"], "friction=1.5x") << w;
  bool force_saves = false;
  for (const Json& e : w["what_if"])
    if (e["what_if"] == "force=2x") force_saves = e["flips"].get<bool>();
  EXPECT_TRUE(force_saves) << w;
}

TEST(FailureAnalysisRuns, AnObjectMovedAfterTheOpenLoopsOnlyLookIsATargetLost) {
  const auto scenario =
      write_scenario("analyze_dynamic", blocks_scenario("dynamic", "[open_loop]", 2));
  const auto run = scenario.parent_path() / "run";
  ASSERT_EQ(run_ggtwin("run " + scenario.string() + " --out " + run.string()).exit_code, 0);
  const Json a = json_of(run_ggtwin("analyze " + run.string() + " --json"));
  ASSERT_GT(a["failed"].get<int>(), 0) << a;
  for (const Json& x : a["attempts_analysed"]) EXPECT_EQ(x["class"], "target_lost") << x;
}

TEST(FailureAnalysisRuns, AnAttemptOutOfTimeIsATimeout) {
  const auto scenario = write_scenario(
      "analyze_timeout", blocks_scenario("static", "[open_loop]", 1, "  max_attempt_s: 2.0\n"));
  const auto run = scenario.parent_path() / "run";
  ASSERT_EQ(run_ggtwin("run " + scenario.string() + " --out " + run.string()).exit_code, 0);
  const Json a = json_of(run_ggtwin("analyze " + run.string() + " --json"));
  ASSERT_EQ(a["failed"], 2) << a;
  for (const Json& x : a["attempts_analysed"]) EXPECT_EQ(x["class"], "timeout") << x;
  EXPECT_EQ(a["unexplained_share"], 0.0);
}

TEST(FailureAnalysisDocs, EveryClassTheToolKnowsIsDocumented) {
  const auto scenario = write_scenario("analyze_docs", blocks_scenario("static", "[open_loop]", 1));
  const auto run = scenario.parent_path() / "run";
  ASSERT_EQ(run_ggtwin("run " + scenario.string() + " --out " + run.string()).exit_code, 0);
  const Json a = json_of(run_ggtwin("analyze " + run.string() + " --json"));
  std::ifstream in(std::filesystem::path(GGTWIN_TEST_SOURCE_DIR) / ".." / "docs" / "analyzing.md");
  const std::string doc((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_FALSE(doc.empty());
  ASSERT_GE(a["classes"].size(), 14u);
  for (const Json& c : a["classes"])
    EXPECT_NE(doc.find("| `" + c["id"].get<std::string>() + "` |"), std::string::npos) << c;
}

TEST(FailureAnalysisRuns, ASuitesFolderIsAnalysedMemberByMemberAndOverAll) {
  const auto suite = write_scenario("analyze_suite",
                                    "name: tiny\nsuite:\n"
                                    "  - {scenario: ok.yaml, name: ok}\n"
                                    "  - {scenario: late.yaml, name: late}\n");
  const auto dir = suite.parent_path();
  std::ofstream(dir / "ok.yaml") << blocks_scenario("static", "[open_loop]", 1);
  std::ofstream(dir / "late.yaml")
      << blocks_scenario("static", "[open_loop]", 1, "  max_attempt_s: 2.0\n");
  const auto out = dir / "out";
  ASSERT_EQ(run_ggtwin("run " + suite.string() + " --out " + out.string()).exit_code, 0);
  const Json a = json_of(
      run_ggtwin("analyze " + out.string() + " --json --html " + (out / "analysis.html").string()));
  ASSERT_EQ(a["members"].size(), 2u) << a;
  EXPECT_EQ(a["attempts"], 4);
  EXPECT_EQ(a["failed"], 2) << a;
  for (const Json& c : a["classes"])
    if (c["id"] == "timeout") {
      EXPECT_EQ(c["count"], 2) << c;
    }
  EXPECT_TRUE(std::filesystem::exists(out / "analysis.html"));
  EXPECT_TRUE(std::filesystem::exists(out / "late" / "analysis.html"));
  EXPECT_EQ(run_ggtwin("analyze " + out.string() + " --attempt 0").exit_code, 2);
}

TEST_F(FailureAnalysis, ThePageShowsEachFailureWithItsTimeline) {
  const Json w = replay(0, "offset_mm=80,0");
  const std::filesystem::path dir = w["replay_dir"].get<std::string>();
  const auto page = dir / "analysis.html";
  ASSERT_EQ(run_ggtwin("analyze " + dir.string() + " --html " + page.string()).exit_code, 0);
  std::ifstream in(page);
  const std::string html((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(html.find("id='job0_0'"), std::string::npos);
  EXPECT_NE(html.find("<svg"), std::string::npos);
  EXPECT_NE(html.find("perception miss"), std::string::npos);
}

TEST_F(FailureAnalysis, BadInputExitsTwoWithOneLine) {
  const std::string run = run_dir().string();
  for (const std::string& args :
       {"analyze " + run + " --attempt 0 --what-if wobble=2",
        "analyze " + run + " --attempt 0 --what-if friction=-1x",
        "analyze " + run + " --attempt 0 --what-if offset_mm=5",
        "analyze " + run + " --attempt 0 --what-if release_mm=0",
        "analyze " + run + " --attempt 99", "analyze " + run + " --attempt x1",
        "analyze " + run + " --what-if none", std::string("analyze /nonexistent/run")}) {
    const auto r = run_ggtwin(args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
    EXPECT_NE(r.output.find("error"), std::string::npos) << args << "\n" << r.output;
  }
  // A replay's own folder cannot be replayed: its change would be lost.
  const Json w = replay(0, "force=0.5x");
  const auto again =
      run_ggtwin("analyze " + w["replay_dir"].get<std::string>() + " --attempt 0 --what-if none");
  EXPECT_EQ(again.exit_code, 2) << again.output;
  // A run.json without the plan cannot be replayed: said, not a crash.
  const auto planless = scratch_dir("analyze_bad_plan");
  std::filesystem::copy(run_dir(), planless / "run", std::filesystem::copy_options::recursive);
  std::ofstream(planless / "run" / "run.json") << "{\"seed\": \"one\"}";
  const auto p =
      run_ggtwin("analyze " + (planless / "run").string() + " --attempt 0 --what-if none");
  EXPECT_EQ(p.exit_code, 2) << p.output;
  EXPECT_NE(p.output.find("run.json"), std::string::npos) << p.output;
  // A torn evidence file is named, not a crash.
  const auto bad = scratch_dir("analyze_bad_evidence");
  std::filesystem::copy(run_dir(), bad / "run", std::filesystem::copy_options::recursive);
  std::ofstream(bad / "run" / "evidence" / "job0_0.json") << "{\"series\": 3}";
  const auto r = run_ggtwin("analyze " + (bad / "run").string() + " --attempt 0");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("job0_0.json"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace ggtwin::test
