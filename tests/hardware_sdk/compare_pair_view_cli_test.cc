// A real run (the stand-in vendor libraries) keeps every frame its detector was given,
// small, in frames/jobJ_K.json; `ggtwin compare TWIN REAL --html OUT` writes a pair
// view of each paired attempt, and in a real headless Chromium it draws both runs'
// frames side by side from file://, each with its grasp where the data puts it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>

#include "cli_process.h"
#include "real_run_support.h"
#include "support/headless_chromium.h"
#include "support/skip_in_ci.h"
#include "test_paths.h"

namespace ggtwin {
namespace {

using Json = nlohmann::json;
using ggtwin_test::html_unescape;
using ggtwin_test::kChromiumFlags;

Json read_json(const std::filesystem::path& file) {
  std::ifstream in(file);
  return Json::parse(in);
}

Json first_record(const std::filesystem::path& run) {
  std::ifstream in(run / "trials.jsonl");
  std::string line;
  std::getline(in, line);
  return Json::parse(line);
}

// Where the pair view draws a frame's grasp centre: the frame scaled to fit 480 x 360.
std::pair<double, double> drawn_centre(const Json& frame) {
  const double s =
      std::min(480.0 / frame["width"].get<double>(), 360.0 / frame["height"].get<double>());
  return {frame["grasp"][0].get<double>() * s, frame["grasp"][1].get<double>() * s};
}

TEST(ComparePairView, ShowsTheTwinsAndTheRobotsFramesSideBySideInARealHeadlessChromium) {
  if (test::run_command("command -v chromium").exit_code != 0)
    GGTWIN_SKIP_MISSING_TOOL("chromium is not installed (scripts/setup-debian.sh installs it)");
  const auto dir = test::scratch_dir("compare_pair_view");
  setenv("FAKE_RS2_DEPTH_DIR", test::write_block_frames("compare_pair_view_frames").c_str(), 1);
  setenv("FAKE_KINOVA_HOLD_UNITS", "3000", 1);
  setenv("FAKE_KINOVA_HOLD_PATTERN", "1", 1);
  // Enter: the empty gripper may close; the mug placed; taken from the fingers.
  const auto answers = dir / "answers.txt";
  std::ofstream(answers) << "\n\n\n\n";
  const auto real = dir / "real";
  const auto r = test::run_ggtwin("run " + test::write_real_scenario(dir, 1).string() + " --out " +
                                  real.string() + " < " + answers.string());
  for (const char* v : {"FAKE_RS2_DEPTH_DIR", "FAKE_KINOVA_HOLD_UNITS", "FAKE_KINOVA_HOLD_PATTERN"})
    unsetenv(v);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // The real attempt's frames: every detection, at most 160 px wide, with the grasp.
  const Json real_rec = first_record(real);
  ASSERT_TRUE(real_rec.contains("decision_frames_file")) << real_rec.dump();
  const Json real_frames =
      read_json(real / real_rec["decision_frames_file"].get<std::string>())["frames"];
  ASSERT_EQ(real_frames.size(), real_rec["trace"]["frames"].get<std::size_t>());
  EXPECT_EQ(real_frames.back()["width"], 160);
  EXPECT_EQ(real_frames.back()["height"], 120);
  ASSERT_TRUE(real_frames.back()["grasp"].is_array());

  // The twin's run of the same protocol, object and seed, its evidence kept.
  const auto twin = dir / "twin";
  const auto t = test::run_ggtwin(
      "run " +
      (std::filesystem::path(GGTWIN_TEST_SOURCE_DIR).parent_path() /
       "apps/scenarios/static_household.yaml")
          .string() +
      " --objects mug --trials 1 --seed 1 --threads 2 --record all --out " + twin.string());
  ASSERT_EQ(t.exit_code, 0) << t.output;
  const Json twin_rec = first_record(twin);
  ASSERT_EQ(twin_rec["controller"], "open_loop");
  const Json twin_frames =
      read_json(twin / twin_rec["evidence_file"].get<std::string>())["replay"]["frames"];
  ASSERT_GE(twin_frames.size(), 1u);
  ASSERT_TRUE(twin_frames.back()["grasp"].is_array());

  const auto page = dir / "out" / "twin_vs_real.html";
  const auto c = test::run_ggtwin("compare " + twin.string() + " " + real.string() + " --html " +
                                  page.string());
  ASSERT_EQ(c.exit_code, 0) << c.output;
  std::ifstream page_in(page);
  const std::string html((std::istreambuf_iterator<char>(page_in)),
                         std::istreambuf_iterator<char>());
  EXPECT_NE(html.find("twin_vs_real_pairs/pair_view.html?p=0"), std::string::npos) << html;

  const std::string view =
      "file://" + (dir / "out" / "twin_vs_real_pairs" / "pair_view.html").string() + "?p=0";
  const auto d =
      test::run_command("chromium" + std::string(kChromiumFlags) + " --dump-dom '" + view + "'");
  ASSERT_EQ(d.exit_code, 0) << d.output;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(d.output, m, std::regex(R"(<pre id="probe">([^<]*)</pre>)")))
      << d.output.substr(0, 2000);
  const Json probe = Json::parse(html_unescape(m[1]));
  // At the end, each side shows its last frame with its grasp, drawn where the data says.
  for (const auto& [side, frames] :
       {std::pair<const char*, const Json*>{"a", &twin_frames}, {"b", &real_frames}}) {
    const Json& p = probe[side];
    EXPECT_EQ(p["frames"].get<std::size_t>(), frames->size()) << side;
    EXPECT_EQ(p["frame"].get<std::size_t>(), frames->size() - 1) << side;
    ASSERT_TRUE(p["grasp_px"].is_array()) << probe.dump();
    const auto [u, v] = drawn_centre(frames->back());
    EXPECT_NEAR(0.5 * (p["grasp_px"][0].get<double>() + p["grasp_px"][2].get<double>()), u, 0.5)
        << side;
    EXPECT_NEAR(0.5 * (p["grasp_px"][1].get<double>() + p["grasp_px"][3].get<double>()), v, 0.5)
        << side;
    const Json& rgb = p["grasp_middle_rgb"];
    EXPECT_GT(rgb[0].get<int>(), 200) << side << " the grasp is not drawn red: " << rgb.dump();
    EXPECT_LT(rgb[1].get<int>(), 140) << side;
    EXPECT_GE(p["colours"].get<int>(), 4) << side << ": the frame looks blank";
  }
  const auto png = dir / "pair.png";
  const auto shot =
      test::run_command("chromium" + std::string(kChromiumFlags) +
                        " --window-size=1100,700 --screenshot=" + png.string() + " '" + view + "'");
  ASSERT_EQ(shot.exit_code, 0) << shot.output;
  ASSERT_TRUE(std::filesystem::exists(png));
  EXPECT_GT(std::filesystem::file_size(png), 20000u) << "a near-empty screenshot";
}

}  // namespace
}  // namespace ggtwin
