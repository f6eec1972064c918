// `ggtwin analyze` on failures that need a scene of their own, in the real twin: a
// heavy stand grasped beside its plate (one finger closes on it, the other on air), a
// light smooth ball that a landing finger rolls away (pushed before closing), and the
// test blocks in a world whose solver runs one iteration a step (a solver artefact).
// Where a replay scripts the failure, the scene's own centred grasp holds, so the
// change is the cause; offsets are taken from where the object lies, not from the
// detection (whose centre the camera's perspective shifts by a few millimetres).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "protocol_test_support.h"

namespace ggtwin::test {
namespace {

using Json = nlohmann::json;

// The test rig (blocks_scenario's, open loop, one attempt per object) on the object set
// `set`, whose manifest is written here with `objects` as its objects list.
std::filesystem::path scene(const std::string& name, const std::string& set,
                            const std::string& objects, const std::string& seed = "7") {
  const auto dir = scratch_dir("scene_" + name + "_objects");
  std::ofstream(dir / (set + ".yaml"))
      << "set: " << set << "\ndescription: \"" << name << "\"\nobjects:\n"
      << objects;
  std::string text = blocks_scenario("static", "[open_loop]", 1);
  text.replace(text.find("[blocks]"), 8, "[" + set + "]");
  const std::size_t dir_at = text.find("objects_dir: ") + 13;
  text.replace(dir_at, text.find('\n', dir_at) - dir_at, dir.string());
  text.replace(text.find("seed: 7"), 7, "seed: " + seed);
  return write_scenario("scene_" + name, text);
}

std::filesystem::path run_scene(const std::filesystem::path& scenario) {
  const auto run = scenario.parent_path() / "run";
  const auto r = run_ggtwin("run " + scenario.string() + " --out " + run.string() + " --threads 1");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return run;
}

double yaw_of(const Json& quat_wxyz) {
  const double w = quat_wxyz[0], x = quat_wxyz[1], y = quat_wxyz[2], z = quat_wxyz[3];
  return std::atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z));
}

// The object's z axis against the vertical (1: upright).
double up_of(const Json& quat_wxyz) {
  const double x = quat_wxyz[1], y = quat_wxyz[2];
  return 1 - 2 * (x * x + y * y);
}

// "offset_mm=DX,DY" that brings the detected grasp of `rec` to `to_xy_m`.
std::string offset_to(const Json& rec, double x_m, double y_m) {
  const Json& g = rec["grasp"]["position_m"];
  std::ostringstream s;
  s << "offset_mm=" << 1000 * (x_m - g[0].get<double>()) << ","
    << 1000 * (y_m - g[1].get<double>());
  return s.str();
}

// The replay of the run's attempt 0 with `what_if`, as `ggtwin analyze` classes it.
Json replayed_verdict(const std::filesystem::path& run, const std::string& what_if) {
  const Json w = json_of(
      run_ggtwin("analyze " + run.string() + " --attempt 0 --what-if " + what_if + " --json"));
  EXPECT_EQ(w["what_if"][0]["success"], false) << what_if << ": " << w;
  const Json a = json_of(
      run_ggtwin("analyze " + w["what_if"][0]["replay_dir"].get<std::string>() + " --json"));
  EXPECT_EQ(a["failed"], 1) << a;
  return a.contains("attempts_analysed") && !a["attempts_analysed"].empty()
             ? a["attempts_analysed"][0]
             : Json();
}

// A 10 mm plate, 60 mm tall, on two 200 mm feet: its 6 kg and rubber friction (1.8) stand
// for a fixture. One pad's 20 N can neither slide it (1.26 x 59 N of table friction) nor
// lift its edge off the long feet (36 N of pad friction against 59 N), while two pads hold
// it (margin 2 x 1.8 x 20 / 59 = 1.2: the centred grasp holds). The grasp moved 8.5 mm
// across the plate: one finger comes down beside it and stalls on it at 20 N, the other
// closes to the middle on air, 3.5 mm short of the plate; the lift slides the one pad
// up the plate and leaves the stand on the table.
TEST(FailureAnalysisScenes, AHeavyPlateGraspedBesideItsMiddleIsOneFinger) {
  const auto run = run_scene(
      scene("stand", "stands",
            "  - name: stand\n    mass_kg: 6.0\n    friction: 1.8\n    parts:\n"
            "      - box: {size_m: [0.010, 0.12, 0.06]}\n"
            "      - box: {size_m: [0.20, 0.012, 0.012]}\n        xyz_m: [0, 0.054, -0.036]\n"
            "      - box: {size_m: [0.20, 0.012, 0.012]}\n        xyz_m: [0, -0.054, -0.036]\n",
            "8"));  // a seed whose drop leaves it standing on its feet
  const Json rec = read_trials(run).at(0);
  ASSERT_TRUE(rec["success"].get<bool>()) << rec;
  const Json& pose = rec["placement"][0]["pose"];
  ASSERT_GT(up_of(pose["quat_wxyz"]), 0.999) << "the stand fell over: " << pose;
  // The plate's normal is the stand's x axis; the detector closes across the plate.
  const double yaw = yaw_of(pose["quat_wxyz"]);
  ASSERT_LT(std::abs(std::sin(rec["grasp"]["angle_rad"].get<double>() - yaw)), 0.1) << rec;
  const Json& c = pose["xyz_m"];
  const Json v = replayed_verdict(run, offset_to(rec, c[0].get<double>() + 0.0085 * std::cos(yaw),
                                                 c[1].get<double>() + 0.0085 * std::sin(yaw)));
  EXPECT_EQ(v["class"], "one_finger") << v;
}

// A table-tennis ball (2.7 g, 40 mm) with a smooth surface (friction 0.15): the grasp
// moved so that a finger comes down on its flank (the tool 30 mm along the grasp axis
// and 18.5 mm across it from the ball's centre). The ball is too light to push the tool
// up by the open loop's 2 N, so the descent goes on and rolls it out from under the
// finger, tens of millimetres, before the fingers close (the centred grasp holds it).
TEST(FailureAnalysisScenes, ABallRolledAwayByALandingFingerIsPushedOrTipped) {
  const auto run = run_scene(scene("ball", "balls",
                                   "  - name: ball\n    mass_kg: 0.0027\n    friction: 0.15\n"
                                   "    parts:\n      - sphere: {radius_m: 0.02}\n"));
  const Json rec = read_trials(run).at(0);
  ASSERT_TRUE(rec["success"].get<bool>()) << rec;
  const Json& c = rec["placement"][0]["pose"]["xyz_m"];
  const double a = rec["grasp"]["angle_rad"].get<double>();
  const double along_m = 0.030, across_m = 0.0185;
  const Json v = replayed_verdict(
      run, offset_to(rec, c[0].get<double>() + along_m * std::cos(a) - across_m * std::sin(a),
                     c[1].get<double>() + along_m * std::sin(a) + across_m * std::cos(a)));
  EXPECT_EQ(v["class"], "pushed_or_tipped") << v;
  EXPECT_NE(v["detail"].get<std::string>().find("finger before the fingers closed"),
            std::string::npos)
      << v;
}

// The test blocks in a world whose constraint solver stops after one iteration a step
// (sim_world's default is 200): the squeeze is never resolved, the pads sink 5 mm into
// the block, and the block falls from the fingers in the lift. With the default solver
// the same blocks are held (FailureAnalysis.TheBaseAttemptsAreHeld).
TEST(FailureAnalysisScenes, ASolverStarvedOfIterationsIsASolverArtefact) {
  std::string text = blocks_scenario("static", "[open_loop]", 1);
  const std::string world = "placement: none";
  text.replace(text.find(world), world.size(), world + ", solver_iterations: 1");
  const auto run = run_scene(write_scenario("scene_starved_solver", text));
  const Json a = json_of(run_ggtwin("analyze " + run.string() + " --json"));
  ASSERT_GE(a["failed"].get<int>(), 1) << a;
  for (const Json& x : a["attempts_analysed"]) {
    EXPECT_EQ(x["class"], "solver_artefact") << x;
    EXPECT_NE(x["detail"].get<std::string>().find("with finger"), std::string::npos) << x;
  }
}

}  // namespace
}  // namespace ggtwin::test
