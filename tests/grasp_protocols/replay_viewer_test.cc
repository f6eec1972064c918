// The 3-D replay `ggtwin report` writes, in a real headless Chromium: the page loads
// from file:// (three.js copied in, no network), marks itself ready, and at a given time
// places the fingers and the block where the twin's log says they were (within 1 mm),
// with every body's mesh loaded from the report's mesh store; its 3-D view is not blank.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <regex>

#include "ggtwin/sim/evidence_meshes.h"
#include "protocol_test_support.h"
#include "support/headless_chromium.h"
#include "support/skip_in_ci.h"

namespace ggtwin::test {
namespace {

using Json = nlohmann::json;
using ggtwin_test::html_unescape;
using ggtwin_test::kChromiumFlags;

double distance(const Json& a, const Json& b) {
  double d2 = 0;
  for (int i = 0; i < 3; ++i) d2 += std::pow(a[i].get<double>() - b[i].get<double>(), 2);
  return std::sqrt(d2);
}

TEST(ReplayViewer, ShowsTheAttemptWhereTheLogSaysInARealHeadlessChromium) {
  if (run_command("command -v chromium").exit_code != 0)
    GGTWIN_SKIP_MISSING_TOOL("chromium is not installed (scripts/setup-debian.sh installs it)");
  const auto scenario = write_scenario("replay", blocks_scenario("static", "[open_loop]", 1));
  const auto run = scenario.parent_path() / "run";
  ASSERT_EQ(run_ggtwin("run " + scenario.string() + " --out " + run.string() +
                       " --threads 2 --record all")
                .exit_code,
            0);
  const auto report = run_ggtwin("report " + run.string());
  ASSERT_EQ(report.exit_code, 0) << report.output;
  EXPECT_NE(report.output.find("2 3-D replays"), std::string::npos) << report.output;
  std::ifstream page(run / "report.html");
  const std::string html((std::istreambuf_iterator<char>(page)), std::istreambuf_iterator<char>());
  EXPECT_NE(html.find("report/replay/viewer.html?a=job0_0"), std::string::npos);

  std::ifstream ev_in(run / "evidence" / "job0_0.json");
  const Json ev = Json::parse(ev_in);
  const Json& replay = ev["replay"];
  const auto body_index = [&](const std::string& name) {
    for (std::size_t i = 0; i < replay["bodies"].size(); ++i)
      if (replay["bodies"][i]["name"] == name) return static_cast<int>(i);
    ADD_FAILURE() << "no body " << name;
    return 0;
  };
  // The bodies' triangles, from the run's mesh store (each mesh stored once).
  const Json meshes = sim::read_replay_meshes(run / "evidence" / "job0_0.json", ev);
  std::size_t triangles = 0;
  for (const Json& b : replay["bodies"])
    triangles += meshes[b["mesh"].get<std::string>()]["f"].size() / 3;
  const std::string viewer = (run / "report" / "replay" / "viewer.html").string();
  for (const double t_s : {1.0, 6.0}) {  // on the approach, and in the lift
    const auto r = run_command("chromium" + std::string(kChromiumFlags) + " --dump-dom 'file://" +
                               viewer + "?a=job0_0&t=" + std::to_string(t_s) + "'");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    std::smatch m;
    ASSERT_TRUE(std::regex_search(r.output, m, std::regex(R"(data-ready="(\d+)\")")))
        << r.output.substr(0, 2000);
    EXPECT_EQ(std::stoul(m[1]), replay["poses"].size());
    ASSERT_TRUE(std::regex_search(r.output, m, std::regex(R"(<pre id="probe">([^<]*)</pre>)")));
    const Json probe = Json::parse(html_unescape(m[1]));
    const int i = probe["index"].get<int>();
    EXPECT_NEAR(probe["t_s"].get<double>(), t_s, 0.011);
    const Json& row = replay["poses"][i];
    for (const char* body : {"finger_left", "finger_right", "block"}) {
      const int b = body_index(body);
      const Json logged = {row[7 * b], row[7 * b + 1], row[7 * b + 2]};
      const Json& shown = probe[std::string(body) == "block" ? "object" : body];
      EXPECT_LE(distance(shown, logged), 0.001) << body << " at " << t_s << " s";
    }
    // The block's place by the evidence's own column, not the replay's poses.
    EXPECT_LE(distance(probe["object"], ev["series"]["focus_xyz_m"][i]), 0.001) << t_s;
    EXPECT_GE(probe["colours"].get<int>(), 8) << "the 3-D view looks blank";
    // Every body's mesh came from report/replay/meshes/.
    EXPECT_EQ(probe["triangles"].get<std::size_t>(), triangles);
    // The open loop looks once, at the start: that frame is shown from then on.
    EXPECT_EQ(probe["frames"].get<std::size_t>(), replay["frames"].size());
    EXPECT_GE(probe["frames"].get<int>(), 1);
    EXPECT_EQ(probe["frame"], probe["frames"].get<int>() - 1) << t_s;
  }
  const auto png = run / "report" / "replay.png";
  const auto shot = run_command("chromium" + std::string(kChromiumFlags) +
                                " --window-size=1200,680 --screenshot=" + png.string() +
                                " 'file://" + viewer + "?a=job0_0&t=6'");
  ASSERT_EQ(shot.exit_code, 0) << shot.output;
  ASSERT_TRUE(std::filesystem::exists(png));
  EXPECT_GT(std::filesystem::file_size(png), 20000u) << "a near-empty screenshot";
}

}  // namespace
}  // namespace ggtwin::test
