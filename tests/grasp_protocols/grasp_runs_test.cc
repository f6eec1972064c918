// The grasp-experiment runner end to end through the CLI, in the real twin (Bullet,
// EGL-rendered SR300, sim Mico + KG-2): determinism whatever the thread count,
// resuming a killed run, refusing a foreign --out, the dynamic protocol's movement
// and the closed loop following it, the open loop's view height, and the report page.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <map>
#include <random>
#include <thread>

#include "protocol_test_support.h"

namespace ggtwin::test {
namespace {

using Json = nlohmann::json;

std::string run_args(const std::filesystem::path& scenario, const std::filesystem::path& out,
                     int threads) {
  return "run " + scenario.string() + " --out " + out.string() + " --threads " +
         std::to_string(threads);
}

TEST(GraspRuns, TwoObjectsTwoAttemptsGiveTheSameTrialsTwiceAndOnOneOrTwoThreads) {
  const auto scenario = write_scenario("det", blocks_scenario("static", "[closed_loop]"));
  const auto base = scenario.parent_path();
  const auto a = run_ggtwin(run_args(scenario, base / "a", 1));
  ASSERT_EQ(a.exit_code, 0) << a.output;
  const auto b = run_ggtwin(run_args(scenario, base / "b", 2));
  ASSERT_EQ(b.exit_code, 0) << b.output;
  const auto c = run_ggtwin(run_args(scenario, base / "c", 2));
  ASSERT_EQ(c.exit_code, 0) << c.output;
  const auto ta = trials_without_timing(base / "a");
  ASSERT_EQ(ta.size(), 4u);  // 2 objects x 2 attempts
  EXPECT_EQ(ta, trials_without_timing(base / "b"));
  EXPECT_EQ(ta, trials_without_timing(base / "c"));
  int held = 0;
  for (const Json& t : read_trials(base / "a")) {
    for (const char* key : {"protocol", "object", "controller", "sigma", "attempt", "success",
                            "placement", "grasp", "trace", "outcome", "hints", "timing"})
      EXPECT_TRUE(t.contains(key)) << key;
    EXPECT_EQ(t["controller"], "closed_loop");
    EXPECT_EQ(t["sigma"], 0.0);
    // A held block was gripped all the way up (the lift is about 30 cm).
    if (t["success"].get<bool>()) {
      ++held;
      EXPECT_GT(t["lift"]["held_to_m"].get<double>(), 0.05) << t;
    }
  }
  EXPECT_GT(held, 0) << "no block held: the held_to_m check saw nothing";
  std::ifstream sf(base / "a" / "summary.json");
  const Json s = Json::parse(sf);
  for (const char* key : {"trials", "successes", "success_rate", "sim_time_s", "wall_time_s",
                          "per_object", "per_sigma"})
    EXPECT_TRUE(s.contains(key)) << key;
  EXPECT_EQ(s["trials"], 4);
  EXPECT_NE(a.output.find("95 %"), std::string::npos) << a.output;
}

// Complete lines of a run's trials.jsonl (a kill may leave a torn last one).
std::size_t complete_lines(const std::filesystem::path& dir) {
  std::ifstream in(dir / "trials.jsonl");
  std::size_t n = 0;
  for (std::string l; std::getline(in, l);) n += Json::parse(l, nullptr, false).is_object();
  return n;
}

TEST(GraspRuns, TwentyKillsAtRandomMomentsLoseAndRepeatNoAttempt) {
  // 2 objects x 15 attempts: enough work that 20 kills land before the run ends.
  const auto scenario = write_scenario("resume", blocks_scenario("static", "[open_loop]", 15));
  const auto base = scenario.parent_path();
  ASSERT_EQ(run_ggtwin(run_args(scenario, base / "clean", 2)).exit_code, 0);
  const auto clean = trials_without_timing(base / "clean");
  ASSERT_EQ(clean.size(), 30u);

  // Killed (SIGKILL) 20 times at seeded random moments and resumed each time. Two kills
  // in three land anywhere from start-up on (loading, planning, mid-attempt); the third
  // waits for the round's first commit, then 0 to 600 ms, so a kill also lands inside
  // the next job's commit.
  const auto out = base / "killed";
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> delay_ms(0, 600), early_ms(0, 1500), kind(0, 2);
  int kills = 0, partial = 0;
  while (kills < 20) {
    const std::size_t at_start = complete_lines(out);
    const pid_t pid = spawn_ggtwin(
        {"run", scenario.string(), "--out", out.string(), "--threads", "2"}, base / "killed.log");
    int status = 0;
    bool exited = false;
    const bool early = kind(rng) != 0;
    for (int i = 0; i < 1200 && !exited && !early && complete_lines(out) == at_start; ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(25));
      exited = waitpid(pid, &status, WNOHANG) == pid;
    }
    if (!exited) {
      std::this_thread::sleep_for(std::chrono::milliseconds(early ? early_ms(rng) : delay_ms(rng)));
      exited = waitpid(pid, &status, WNOHANG) == pid;
    }
    ASSERT_FALSE(exited) << "the run ended after " << kills << " kills (status " << status
                         << "): give it more work";
    kill(pid, SIGKILL);
    waitpid(pid, &status, 0);
    ++kills;
    const std::size_t n = complete_lines(out);
    ASSERT_LE(n, clean.size());
    partial += n > 0 && n < clean.size();
  }
  EXPECT_GE(partial, 5) << "too few kills left some but not all attempts on disk";
  // A torn tail, as a kill in the middle of a write leaves one.
  std::ofstream(out / "trials.jsonl", std::ios::app) << R"({"job": 99, "job_li)";
  const auto again = run_ggtwin(run_args(scenario, out, 2));
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_EQ(trials_without_timing(out), clean);
}

TEST(GraspRuns, AnOutFolderOfAnotherRunIsRefused) {
  const auto scenario = write_scenario("foreign", blocks_scenario("static", "[open_loop]", 1));
  const auto out = scenario.parent_path() / "out";
  ASSERT_EQ(run_ggtwin(run_args(scenario, out, 1) + " --objects block").exit_code, 0);
  const auto r = run_ggtwin(run_args(scenario, out, 1) + " --objects block --seed 8");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("different run"), std::string::npos) << r.output;
}

TEST(GraspRuns, BadObjectsAndKeysAreOneLineErrors) {
  const auto scenario = write_scenario("bad", blocks_scenario("static", "[open_loop]"));
  const auto r =
      run_ggtwin(run_args(scenario, scenario.parent_path() / "o", 1) + " --objects nope");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("no object 'nope'"), std::string::npos) << r.output;
  const auto bad_key =
      write_scenario("bad_key", blocks_scenario("static", "[open_loop]", 2, "  trails: 3\n"));
  const auto k = run_ggtwin(run_args(bad_key, bad_key.parent_path() / "o", 1));
  EXPECT_EQ(k.exit_code, 2) << k.output;
  EXPECT_NE(k.output.find("trails"), std::string::npos) << k.output;
  const auto t = run_ggtwin(run_args(scenario, scenario.parent_path() / "o2", 1) + " --trials 0");
  EXPECT_EQ(t.exit_code, 2) << t.output;
}

// Scripted dynamic case: the block is moved (>= 100 mm, >= 25 deg) while the closed
// loop approaches; the loop must close over the block's new position, not the old one.
TEST(GraspRuns, TheClosedLoopFollowsAnObjectMovedDuringTheAttempt) {
  const auto scenario = write_scenario("dynamic", blocks_scenario("dynamic", "[closed_loop]", 1));
  const auto out = scenario.parent_path() / "out";
  const auto r = run_ggtwin(run_args(scenario, out, 1) + " --objects block");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto trials = read_trials(out);
  ASSERT_EQ(trials.size(), 1u);
  const Json& t = trials[0];
  ASSERT_TRUE(t.contains("movement")) << t.dump(2);
  EXPECT_GE(t["movement"]["translation_m"].get<double>(), 0.100);
  EXPECT_GE(std::abs(t["movement"]["rotation_deg"].get<double>()), 25.0);
  // Where the block was when the gripper closed, against where it was placed.
  Json close_phase;
  for (const Json& p : t["trace"]["phases"])
    if (p["phase"] == "close") close_phase = p;
  ASSERT_FALSE(close_phase.is_null()) << t["trace"].dump(2);
  const auto& placed = t["placement"][0]["pose"]["xyz_m"];
  const auto& at_close = close_phase["objects_xyz_m"]["block"];
  const double moved_m = std::hypot(at_close[0].get<double>() - placed[0].get<double>(),
                                    at_close[1].get<double>() - placed[1].get<double>());
  EXPECT_GT(moved_m, 0.08);
  const auto& tool = close_phase["tool_xyz_m"];
  EXPECT_LT(std::hypot(tool[0].get<double>() - at_close[0].get<double>(),
                       tool[1].get<double>() - at_close[1].get<double>()),
            0.03)
      << "the tool closed away from the moved block";
  EXPECT_GT(std::hypot(tool[0].get<double>() - placed[0].get<double>(),
                       tool[1].get<double>() - placed[1].get<double>()),
            0.08)
      << "the tool closed where the block used to be";
}

// The paper's open loop looks from 350 mm above the table, its closed loop starts from
// 400 mm: with view_tool_z_m the open loop first moves straight down to its view.
TEST(GraspRuns, TheOpenLoopLooksFromItsViewHeight) {
  auto camera_z_of_grasp = [](const std::string& name, const std::string& controllers) {
    const auto scenario = write_scenario(name, blocks_scenario("static", controllers, 1));
    const auto out = scenario.parent_path() / "out";
    const auto r = run_ggtwin(run_args(scenario, out, 1) + " --objects block");
    EXPECT_EQ(r.exit_code, 0) << r.output;
    const auto trials = read_trials(out);
    if (trials.size() != 1u) return std::pair{0.0, std::string("no trial")};
    const Json& t = trials[0];
    return std::pair{t["grasp"]["frame_T_base_camera"]["xyz_m"][2].get<double>(),
                     t["trace"]["phases"][0]["phase"].get<std::string>()};
  };
  const auto [start_z_m, start_phase] = camera_z_of_grasp("view_start", "[open_loop]");
  EXPECT_NEAR(start_z_m, 0.40, 0.005);
  EXPECT_NE(start_phase, "view");
  const auto [view_z_m, view_phase] =
      camera_z_of_grasp("view_low", "{open_loop: {view_tool_z_m: 0.27}}");
  EXPECT_NEAR(view_z_m, 0.35, 0.005);
  EXPECT_EQ(view_phase, "view");
  const auto bad =
      write_scenario("view_bad", blocks_scenario("static", "{open_loop: {view_tool_z_m: -1}}", 1));
  const auto b = run_ggtwin(run_args(bad, bad.parent_path() / "out", 1));
  EXPECT_EQ(b.exit_code, 2) << b.output;
  EXPECT_NE(b.output.find("view_tool_z_m"), std::string::npos) << b.output;
}

// With the GG-CNN detector (the shipped model), each trial says what the detector's
// geometric checks found of the grasp it went for, and of its frame's other candidates.
TEST(GraspRuns, TheTrialSaysWhatTheDetectorFoundOfTheChosenGrasp) {
  std::string text = blocks_scenario("static", "[open_loop]", 1);
  const std::string plain = "detector: nearest_surface_detector\n";
  ASSERT_NE(text.find(plain), std::string::npos) << text;
  text.replace(text.find(plain), plain.size(), "detector: {plugin: ggcnn, threads: 1, top_k: 8}\n");
  const auto scenario = write_scenario("detector_check", text);
  const auto out = scenario.parent_path() / "out";
  const auto r = run_ggtwin(run_args(scenario, out, 1) + " --objects block");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto trials = read_trials(out);
  ASSERT_EQ(trials.size(), 1u);
  const Json& c = trials[0]["grasp"]["detector_check"];
  ASSERT_TRUE(c.is_object()) << trials[0]["grasp"];
  const std::string check = c["check"].get<std::string>();
  EXPECT_TRUE(check == "fits" || check == "too_wide" || check == "finger_blocked" ||
              check == "on_table")
      << check;
  // The open loop goes for the first candidate of its one frame.
  EXPECT_EQ(c["candidate"], 0);
  EXPECT_EQ(c["distance_px"], 0.0);
  EXPECT_GE(c["candidates"].get<int>(), 1);
  EXPECT_LE(c["candidates_fit"].get<int>(), c["candidates"].get<int>());
  // A lone 40 x 50 mm block the fingers open around: the first candidate fits, across
  // at most the block's diagonal, and nothing stands under a finger.
  EXPECT_EQ(check, "fits") << trials[0]["grasp"];
  ASSERT_TRUE(c["object_extent_m"].is_number()) << c;
  EXPECT_LT(c["object_extent_m"].get<double>(), 0.065) << c;
  EXPECT_GT(c["object_extent_m"].get<double>(), 0.035) << c;
  EXPECT_TRUE(c["finger_excess_m"].is_null() || c["finger_excess_m"].get<double>() < 0.003) << c;
  // Where the detector's time went, summed over the attempt's frames: the stages run
  // inside the detector's total.
  const Json& t = trials[0]["timing"];
  double stages_ms = 0.0;
  for (const char* stage : {"preprocess", "network", "postprocess", "grasps"}) {
    ASSERT_TRUE(t["detect_ms_by_stage"][stage].is_number()) << stage << ": " << t;
    stages_ms += t["detect_ms_by_stage"][stage].get<double>();
  }
  EXPECT_GT(t["detect_ms_by_stage"]["network"].get<double>(), 0.0) << t;
  EXPECT_LE(stages_ms, t["detect_ms_total"].get<double>()) << t;
  // The model-free detector checks nothing and says nothing.
  const auto plain_scenario =
      write_scenario("detector_check_plain", blocks_scenario("static", "[open_loop]", 1));
  const auto plain_out = plain_scenario.parent_path() / "out";
  ASSERT_EQ(run_ggtwin(run_args(plain_scenario, plain_out, 1) + " --objects block").exit_code, 0);
  EXPECT_FALSE(read_trials(plain_out)[0]["grasp"].contains("detector_check"));
}

TEST(GraspRuns, ReportWritesAPageWithTableAndPlot) {
  const auto scenario = write_scenario(
      "report", blocks_scenario("kinematic_error", "[open_loop]", 1, "  sigmas: [0, 0.15]\n"));
  const auto out = scenario.parent_path() / "out";
  ASSERT_EQ(run_ggtwin(run_args(scenario, out, 2)).exit_code, 0);
  const auto r = run_ggtwin("report " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream in(out / "report.html");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string html = ss.str();
  // The table's row per sigma holds that sigma's count of the trials, and the last row
  // all of them.
  std::map<std::string, std::pair<int, int>> by_sigma;  // held, attempts
  int held = 0, attempts = 0;
  for (const auto& t : read_trials(out)) {
    char sigma[32];
    std::snprintf(sigma, sizeof sigma, "%g", t["sigma"].get<double>());
    auto& [k, n] = by_sigma[sigma];
    k += t["success"].get<bool>() ? 1 : 0;
    held += t["success"].get<bool>() ? 1 : 0;
    ++n;
    ++attempts;
  }
  ASSERT_EQ(by_sigma.size(), 2u);
  for (const auto& [sigma, kn] : by_sigma) {
    const std::string row = "<tr><td>" + sigma + "</td><td>" + std::to_string(kn.first) + "/" +
                            std::to_string(kn.second) + " &nbsp;";
    EXPECT_NE(html.find(row), std::string::npos) << row << "\n" << html.substr(0, 2000);
  }
  EXPECT_NE(html.find("<td>all</td><td>" + std::to_string(held) + "/" + std::to_string(attempts) +
                      " &nbsp;"),
            std::string::npos);
  EXPECT_NE(html.find("success_vs_sigma.svg"), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(out / "report" / "success_vs_sigma.svg"));
  // Each attempt names its object set; the plot marks the paper's figures at 0.15.
  for (const auto& t : read_trials(out)) EXPECT_EQ(t["object_set"], "blocks") << t;
  std::ifstream svg_in(out / "report" / "success_vs_sigma.svg");
  std::stringstream svg;
  svg << svg_in.rdbuf();
  EXPECT_NE(svg.str().find("open_loop"), std::string::npos);
  EXPECT_NE(svg.str().find("paper, &#963; = 0.15"), std::string::npos);
  const auto missing = run_ggtwin("report " + (out / "nothing").string());
  EXPECT_EQ(missing.exit_code, 2) << missing.output;
}

}  // namespace
}  // namespace ggtwin::test
