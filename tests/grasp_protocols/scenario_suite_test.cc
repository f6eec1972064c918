// A suite file runs each member scenario into its own folder, as `ggtwin run` would,
// prints one table beside the paper's figures and gets one report; bad suites are
// refused before anything runs.
#include "ggtwin/scenario_suite.h"

#include <gtest/gtest.h>

#include <fstream>

#include "protocol_test_support.h"

namespace ggtwin::test {
namespace {

using Json = nlohmann::json;

std::string read_file(const std::filesystem::path& f) {
  std::ifstream in(f);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Two blocks scenarios beside a suite file naming them.
std::filesystem::path write_suite(const std::string& name, const std::string& suite_text) {
  const auto suite = write_scenario(name, suite_text);
  const auto dir = suite.parent_path();
  std::ofstream(dir / "closed.yaml") << blocks_scenario("static", "[closed_loop]", 1);
  std::ofstream(dir / "open.yaml") << blocks_scenario("static", "[open_loop]", 1);
  return suite;
}

constexpr char kTwoMembers[] =
    "name: tiny\n"
    "suite:\n"
    "  - {scenario: closed.yaml, name: closed, expected_wall_min: 0.5,\n"
    "     paper: {closed_loop: \"1/2\"}}\n"
    "  - {scenario: open.yaml, name: open, expected_wall_min: 0.25,\n"
    "     paper: {open_loop: \"90 %\"}}\n";

TEST(ScenarioSuite, EachMemberRunsIntoItsFolderAsAlone) {
  const auto suite = write_suite("suite_runs", kTwoMembers);
  const auto dir = suite.parent_path();
  const auto r = run_ggtwin("run " + suite.string() + " --out " + (dir / "out").string() +
                            " --threads 2 --trials 2");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // 0.5 + 0.25 min at the members' 1 trial, scaled to --trials 2.
  EXPECT_NE(r.output.find("expected wall time on 2 cores about 2 min"), std::string::npos)
      << r.output;
  const auto alone = run_ggtwin("run " + (dir / "closed.yaml").string() + " --out " +
                                (dir / "alone").string() + " --threads 1 --trials 2");
  ASSERT_EQ(alone.exit_code, 0) << alone.output;
  EXPECT_EQ(trials_without_timing(dir / "out" / "closed"), trials_without_timing(dir / "alone"));
  EXPECT_EQ(read_trials(dir / "out" / "open").size(), 4u);  // 2 blocks x 2 attempts

  std::ifstream sf(dir / "out" / "suite.json");
  const Json s = Json::parse(sf);
  ASSERT_EQ(s["members"].size(), 2u);
  EXPECT_EQ(s["members"][0]["name"], "closed");
  EXPECT_EQ(s["members"][0]["exit_code"], 0);
  EXPECT_EQ(s["members"][1]["paper"]["open_loop"], "90 %");

  const std::vector<SuiteRow> rows = suite_rows(dir / "out");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].experiment, "closed");
  EXPECT_EQ(rows[0].row, "closed_loop");
  EXPECT_EQ(rows[0].trials, 4);
  EXPECT_EQ(rows[0].paper, "1/2");
  ASSERT_TRUE(rows[0].paper_fraction.has_value());
  EXPECT_DOUBLE_EQ(*rows[0].paper_fraction, 0.5);
  EXPECT_LE(rows[0].ci95_low, rows[0].ci95_high);
  EXPECT_NE(r.output.find("twin inside"), std::string::npos) << r.output;
  // The paper's 1/2 as an interval, and the twin's rate against it.
  EXPECT_NEAR(rows[0].paper_ci95_low, 0.0945, 1e-3);
  EXPECT_NEAR(rows[0].paper_ci95_high, 0.9055, 1e-3);
  ASSERT_TRUE(rows[0].twin_inside_paper.has_value());
  const double rate = static_cast<double>(rows[0].successes) / rows[0].trials;
  EXPECT_EQ(*rows[0].twin_inside_paper,
            rate >= rows[0].paper_ci95_low && rate <= rows[0].paper_ci95_high);

  const auto rep = run_ggtwin("report " + (dir / "out").string());
  ASSERT_EQ(rep.exit_code, 0) << rep.output;
  const std::string page = read_file(dir / "out" / "report.html");
  EXPECT_NE(page.find("closed/report.html"), std::string::npos);
  EXPECT_NE(page.find("90 %"), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "open" / "report.html"));
}

TEST(ScenarioSuite, BadSuitesAreRefusedBeforeAnythingRuns) {
  struct Case {
    const char* name;
    std::string text;
    const char* says;
  };
  const std::vector<Case> cases = {
      {"missing", "suite:\n  - {scenario: nowhere.yaml}\n", "not found"},
      {"unknown_key", "suite:\n  - {scenario: closed.yaml, trails: 3}\n", "trails"},
      {"twice", "suite:\n  - {scenario: closed.yaml}\n  - {scenario: closed.yaml}\n",
       "two members"},
      {"figure", "suite:\n  - {scenario: closed.yaml, paper: {closed_loop: lots}}\n", "k/n"},
      {"empty", "suite: []\n", "list of members"},
  };
  for (const Case& c : cases) {
    const auto suite = write_suite(std::string("suite_bad_") + c.name, c.text);
    const auto out = suite.parent_path() / "out";
    const auto r = run_ggtwin("run " + suite.string() + " --out " + out.string());
    EXPECT_EQ(r.exit_code, 2) << c.name << ": " << r.output;
    EXPECT_NE(r.output.find(c.says), std::string::npos) << c.name << ": " << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << c.name << r.output;
    EXPECT_FALSE(std::filesystem::exists(out)) << c.name;
  }
  const auto suite = write_suite("suite_no_out", kTwoMembers);
  const auto r = run_ggtwin("run " + suite.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--out"), std::string::npos) << r.output;
}

TEST(ScenarioSuite, ThePapersFiguresReadAsCountsOrPercentages) {
  EXPECT_NEAR(*paper_fraction("109/120"), 109.0 / 120.0, 1e-12);
  EXPECT_NEAR(*paper_fraction("73 %"), 0.73, 1e-12);
  EXPECT_FALSE(paper_fraction("5/4").has_value());
  EXPECT_FALSE(paper_fraction("1/0").has_value());
  EXPECT_FALSE(paper_fraction("lots").has_value());
  EXPECT_FALSE(paper_fraction("50/60x").has_value());
  EXPECT_FALSE(paper_fraction("120 %").has_value());
  EXPECT_EQ(paper_count("109/120", 7), std::make_pair(std::int64_t{109}, std::int64_t{120}));
  EXPECT_EQ(paper_count("73 %", 120), std::make_pair(std::int64_t{88}, std::int64_t{120}));
  EXPECT_FALSE(paper_count("73 %", 0).has_value());
}

}  // namespace
}  // namespace ggtwin::test
