// Kinematic error's sigma = 0 is the paper's static experiment: a kinematic-error run
// given the static run as its baseline takes the static records for its sigma = 0
// jobs, and they are exactly what it would have made itself (records, decision frames,
// evidence); a static run of another rig is not used; a suite's baseline must name a
// member that runs earlier.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

#include "protocol_test_support.h"

namespace ggtwin::test {
namespace {

using Json = nlohmann::json;

std::string file_text(const std::filesystem::path& f) {
  std::ifstream in(f, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(BaselineRuns, SigmaZeroTakesTheStaticRecordsAndTheyAreWhatTheRunWouldHaveMade) {
  const std::string controllers = "[open_loop, closed_loop]";
  const auto st = write_scenario("baseline_static", blocks_scenario("static", controllers, 2));
  const auto ke = write_scenario(
      "baseline_ke", blocks_scenario("kinematic_error", controllers, 2, "  sigmas: [0, 0.1]\n"));
  const auto dir = ke.parent_path();
  ASSERT_EQ(run_ggtwin("run " + st.string() + " --out " + (dir / "static").string()).exit_code, 0);
  const auto plain = run_ggtwin("run " + ke.string() + " --out " + (dir / "plain").string());
  ASSERT_EQ(plain.exit_code, 0) << plain.output;
  const auto based = run_ggtwin("run " + ke.string() + " --out " + (dir / "based").string() +
                                " --baseline " + (dir / "static").string() + " --record all");
  ASSERT_EQ(based.exit_code, 0) << based.output;
  const std::vector<Json> a = read_trials(dir / "plain"), b = read_trials(dir / "based");
  ASSERT_EQ(a.size(), b.size());
  int taken = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    SCOPED_TRACE("line " + std::to_string(i));
    Json x = a[i], y = b[i];
    const bool from_baseline = y["timing"].contains("taken_from");
    EXPECT_EQ(from_baseline, x["sigma"].get<double>() == 0.0) << y.dump();
    taken += from_baseline;
    for (Json* r : {&x, &y})
      for (const char* k : {"timing", "evidence_file"}) r->erase(k);
    EXPECT_EQ(x, y);
    if (a[i].contains("frame_file")) {
      const std::string f = a[i]["frame_file"].get<std::string>();
      EXPECT_EQ(file_text(dir / "plain" / f), file_text(dir / "based" / f)) << f;
    }
    if (from_baseline && a[i].contains("evidence_file")) {
      const std::string f = a[i]["evidence_file"].get<std::string>();
      EXPECT_EQ(file_text(dir / "plain" / f), file_text(dir / "based" / f)) << f;
      // With the meshes it names, from the baseline's mesh store.
      const Json ev = Json::parse(file_text(dir / "based" / f));
      for (const auto& [hash, file] : ev["replay"]["meshes"].items())
        EXPECT_TRUE(std::filesystem::exists(dir / "based" / "evidence" / file.get<std::string>()))
            << hash;
    }
  }
  EXPECT_EQ(taken, 2 * 2 * 2) << based.output;  // 2 blocks x 2 trials x 2 controllers
  EXPECT_NE(based.output.find("8 jobs taken from the baseline runs"), std::string::npos)
      << based.output;
}

TEST(BaselineRuns, AStaticRunOfAnotherRigIsNotUsed) {
  std::string text = blocks_scenario("static", "[open_loop]", 1);
  const std::string camera = "camera: {plugin: sim_camera, render_robot: false}";
  text.replace(text.find(camera), camera.size(),
               "camera: {plugin: sim_camera, render_robot: true}");
  const auto st = write_scenario("baseline_other_rig", text);
  const auto ke = write_scenario(
      "baseline_other_ke", blocks_scenario("kinematic_error", "[open_loop]", 1, "  sigmas: [0]\n"));
  const auto dir = ke.parent_path();
  ASSERT_EQ(run_ggtwin("run " + st.string() + " --out " + (dir / "static").string()).exit_code, 0);
  const auto r = run_ggtwin("run " + ke.string() + " --out " + (dir / "ke").string() +
                            " --baseline " + (dir / "static").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("not used: its rig is configured otherwise"), std::string::npos)
      << r.output;
  for (const Json& rec : read_trials(dir / "ke"))
    EXPECT_FALSE(rec["timing"].contains("taken_from"));
}

TEST(BaselineRuns, ASuiteBaselineMustNameAnEarlierMember) {
  const auto ke = write_scenario(
      "baseline_suite", blocks_scenario("kinematic_error", "[open_loop]", 1, "  sigmas: [0]\n"));
  const auto suite = ke.parent_path() / "suite.yaml";
  std::ofstream(suite) << "name: s\nsuite:\n  - scenario: scenario.yaml\n    baseline: [later]\n";
  const auto r =
      run_ggtwin("run " + suite.string() + " --out " + (ke.parent_path() / "o").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("'baseline' must name a member that runs before this one"),
            std::string::npos)
      << r.output;
}

}  // namespace
}  // namespace ggtwin::test
